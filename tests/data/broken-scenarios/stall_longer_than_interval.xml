<!-- expect: broken-scenarios/stall_longer_than_interval.xml:3: <stall>: for_ms="5" is longer than every_ms="4": a task stalled all the time never runs -->
<scenario name="x" duration_s="10">
  <stall task="fast" every_ms="4" for_ms="5"/>
</scenario>
