<!-- expect: broken-scenarios/stall_unknown_task.xml:3: <stall>: no task 'fats' in deployment sim; did you mean 'fast'? -->
<scenario name="x" duration_s="10">
  <stall task="fats" every_ms="40" for_ms="5"/>
</scenario>
