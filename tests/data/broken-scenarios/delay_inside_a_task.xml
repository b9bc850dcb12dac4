<!-- expect: broken-scenarios/delay_inside_a_task.xml:3: <delay>: az.gyro is fed by plant.gyro in the same task; a <delay> models a link between tasks or processes -->
<scenario name="x" duration_s="10">
  <delay to="az.gyro" latency_ms="1"/>
</scenario>
