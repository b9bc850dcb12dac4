<!-- expect: broken-scenarios/delay_unconnected_input.xml:3: <delay>: no connection of deployment sim goes to az.nothing; a <delay> names the input end of a <connect> -->
<scenario name="x" duration_s="10">
  <delay to="az.nothing" latency_ms="1"/>
</scenario>
