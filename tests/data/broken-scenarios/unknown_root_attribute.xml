<!-- expect: broken-scenarios/unknown_root_attribute.xml:2: <scenario>: unknown attribute 'duraton'; allowed here: name, duration_s -->
<scenario name="x" duration_s="10" duraton="3">
  <command t_s="0.5" mode="stop"/>
</scenario>
