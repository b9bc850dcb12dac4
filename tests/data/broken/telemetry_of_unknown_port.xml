<!-- expect: broken/telemetry_of_unknown_port.xml:19: <telemetry>: telemetry port: component 'az' has no port 'telemtry'; did you mean 'telemetry'? ports: gyro, rate_request, rw_command, telemetry -->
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
  <connect from="az.telemetry" to="pivot.az_loop"/>
  <connect from="pivot.pivot_command" to="plant.pivot_command"/>
  <telemetry port="az.telemtry" rate_hz="10"/>
</deployment>
