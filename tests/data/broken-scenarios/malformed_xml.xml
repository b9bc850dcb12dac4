<!-- expect: broken-scenarios/malformed_xml.xml:4: malformed XML: Opening and ending tag mismatch: command line 3 and scenario -->
<scenario name="x" duration_s="10">
  <command t_s="0.5" mode="stop">
</scenario>
