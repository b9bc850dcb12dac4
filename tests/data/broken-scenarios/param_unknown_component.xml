<!-- expect: broken-scenarios/param_unknown_component.xml:3: <param>: no component 'plnat' in deployment sim; did you mean 'plant'? -->
<scenario name="x" duration_s="10">
  <param component="plnat" name="el_initial_deg" value="40"/>
</scenario>
