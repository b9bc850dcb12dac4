<!-- expect: broken-scenarios/duration_negative.xml:2: <scenario>: attribute duration_s="-5" must be a finite number in 0.001..1e+07 s -->
<scenario name="x" duration_s="-5">
  <command t_s="0.5" mode="stop"/>
</scenario>
