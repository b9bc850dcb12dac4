<!-- expect: broken-scenarios/param_out_of_range.xml:3: <param>: plant.el_initial_deg: 95 is out of range; expected 0..90 deg -->
<scenario name="x" duration_s="10">
  <param component="plant" name="el_initial_deg" value="95"/>
</scenario>
