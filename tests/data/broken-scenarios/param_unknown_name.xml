<!-- expect: broken-scenarios/param_unknown_name.xml:3: <param>: plant has no parameter 'el_initial'; did you mean 'el_initial_deg'? -->
<scenario name="x" duration_s="10">
  <param component="plant" name="el_initial" value="40"/>
</scenario>
