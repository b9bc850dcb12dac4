<!-- expect: broken-scenarios/command_attribute_typo.xml:3: <command>: unknown attribute 'el_degree'; did you mean 'el_deg'? allowed here: t_s, mode, az_deg, el_deg, center_az_deg, amplitude_deg, accel_dps2, el_step_deg, el_step_every, el_step_count -->
<scenario name="x" duration_s="10">
  <command t_s="0.5" mode="goto" az_deg="196" el_degree="40"/>
</scenario>
