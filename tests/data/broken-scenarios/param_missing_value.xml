<!-- expect: broken-scenarios/param_missing_value.xml:3: <param>: missing attribute 'value' (e.g. value="1.5") -->
<scenario name="x" duration_s="10">
  <param component="plant" name="el_initial_deg"/>
</scenario>
