<!-- expect: broken/rate_too_many_decimals.xml:10: <task>: attribute rate_hz="120.0000000001" must be a positive decimal number of Hz up to the ceiling of 100000, with at most 9 decimals (e.g. 13000 or 119.1) -->
<deployment name="broken">
  <process name="sim">
    <task name="fast" rate_hz="13000" priority="80">
      <component name="plant" type="GondolaPlant"/>
      <component name="az" type="ReactionWheelLoop">
        <param name="g_p">40000</param>
      </component>
    </task>
    <task name="frame" rate_hz="120.0000000001" priority="60">
      <component name="pivot" type="PivotLoop"/>
    </task>
  </process>
  <connect from="plant.gyro" to="az.gyro"/>
  <connect from="az.rw_command" to="plant.rw_command"/>
  <connect from="plant.rw_state" to="pivot.rw_state"/>
  <connect from="az.telemetry" to="pivot.az_loop"/>
  <connect from="pivot.pivot_command" to="plant.pivot_command"/>
  <telemetry port="az.telemetry" rate_hz="10"/>
</deployment>
