<!-- expect: broken-scenarios/command_time_negative.xml:3: <command>: attribute t_s="-1" must be a finite number in 0..1e+07 s -->
<scenario name="x" duration_s="10">
  <command t_s="-1" mode="stop"/>
</scenario>
