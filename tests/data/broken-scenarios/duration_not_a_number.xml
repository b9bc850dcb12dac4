<!-- expect: broken-scenarios/duration_not_a_number.xml:2: <scenario>: attribute duration_s="ten" must be a finite number in 0.001..1e+07 s -->
<scenario name="x" duration_s="ten">
  <command t_s="0.5" mode="stop"/>
</scenario>
