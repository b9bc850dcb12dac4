<!-- expect: broken/latency_inside_a_task.xml:14: <connect>: latency_ticks on a connection inside task 'fast': plant and az run one after the other in each step, so the link has no latency to model; leave latency_ticks out, or place them in different tasks -->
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
  <connect from="plant.gyro" to="az.gyro" latency_ticks="1"/>
  <connect from="az.rw_command" to="plant.rw_command"/>
  <connect from="plant.rw_state" to="pivot.rw_state"/>
  <connect from="az.telemetry" to="pivot.az_loop"/>
  <connect from="pivot.pivot_command" to="plant.pivot_command"/>
</deployment>
