<!-- expect: broken/latency_on_a_command_queue.xml:12: <connect>: latency_ticks applies to sampled inputs; modes.command is a command queue, which takes each command at its writer's step -->
<deployment name="broken">
  <process name="pcm">
    <task name="scenario" rate_hz="10">
      <component name="scenario" type="ScenarioPlayer"/>
    </task>
    <task name="frame" rate_hz="120">
      <component name="modes" type="ObservingModes"/>
      <component name="sky" type="SkyClock"/>
    </task>
  </process>
  <connect from="scenario.mode_command" to="modes.command" latency_ticks="2"/>
  <connect from="modes.ack" to="scenario.mode_ack"/>
  <connect from="sky.sky" to="modes.sky"/>
</deployment>
