<!-- expect: broken-scenarios/delay_not_a_port.xml:3: <delay>: to="az": expected component.port (e.g. az.rate_request) -->
<scenario name="x" duration_s="10">
  <delay to="az" latency_ms="1"/>
</scenario>
