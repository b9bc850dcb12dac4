<!-- expect: broken-scenarios/delay_negative_latency.xml:3: <delay>: attribute latency_ms="-1" must be a finite number in 0..1e+06 ms -->
<scenario name="x" duration_s="10">
  <delay to="az.rate_request" latency_ms="-1"/>
</scenario>
