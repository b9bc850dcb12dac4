<!-- expect: broken/latency_ticks_not_whole.xml:17: <connect>: attribute latency_ticks="1.5" must be a whole number of the writing task's periods in 0..1000 (e.g. 1) -->
<deployment name="broken">
  <process name="sim">
    <task name="fast" rate_hz="13000" priority="80">
      <component name="plant" type="GondolaPlant"/>
      <component name="az" type="ReactionWheelLoop">
        <param name="g_p">40000</param>
      </component>
    </task>
    <task name="frame" rate_hz="120" priority="60">
      <component name="pivot" type="PivotLoop"/>
    </task>
  </process>
  <connect from="plant.gyro" to="az.gyro"/>
  <connect from="az.rw_command" to="plant.rw_command"/>
  <connect from="plant.rw_state" to="pivot.rw_state"/>
  <connect from="az.telemetry" to="pivot.az_loop" latency_ticks="1.5"/>
  <connect from="pivot.pivot_command" to="plant.pivot_command"/>
  <telemetry port="az.telemetry" rate_hz="10"/>
</deployment>
