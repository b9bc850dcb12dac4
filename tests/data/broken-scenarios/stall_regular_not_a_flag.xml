<!-- expect: broken-scenarios/stall_regular_not_a_flag.xml:3: <stall>: regular="yes": expected true or false -->
<scenario name="x" duration_s="10">
  <stall task="fast" every_ms="40" for_ms="5" regular="yes"/>
</scenario>
