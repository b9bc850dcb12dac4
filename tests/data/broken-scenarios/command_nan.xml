<!-- expect: broken-scenarios/command_nan.xml:3: <command>: attribute az_deg="nan" must be a finite number in -1e+06..1e+06 deg -->
<scenario name="x" duration_s="10">
  <command t_s="0.5" mode="goto" az_deg="nan" el_deg="40"/>
</scenario>
