<?xml version="1.0"?>
<!-- The flight-like partition of sim-distributed.xml (the same graph and hosts), for soaks under
     faults (gondola soak, docs/soak.md): every process is started again when it fails, up to 20
     times, so that a soak may kill each of them more than once. The ACS too: restarting it
     restarts the simulated plant at rest, which a flight's ACS would not do, but which lets the
     soak kill the 13 kHz loop's process and see the flight computer's side go safe and come back. -->
<deployment name="soak" domain="42" qos="qos.xml">
  <process name="acs" host="acs" restart="on-failure" max_restarts="20">
    <task name="fast" rate_hz="13000" priority="80" cpu="1">
      <component name="plant" type="GondolaPlant"/>
      <component name="az" type="ReactionWheelLoop">
        <param name="telemetry_every_n">108</param>
      </component>
      <component name="scorer" type="ClosedLoopScorer"/>
    </task>
  </process>
  <process name="pcm" host="fc" restart="on-failure" max_restarts="20">
    <task name="frame" rate_hz="120" priority="60">
      <component name="sky" type="SkyClock"/>
      <component name="scenario" type="ScenarioPlayer"/>
      <component name="pointing" type="PointingEstimator"/>
      <component name="modes" type="ObservingModes"/>
      <component name="hwp" type="HalfWavePlate"/>
      <component name="pivot" type="PivotLoop"/>
      <component name="el" type="ElevationDrive"/>
    </task>
  </process>
  <process name="monitor" host="ground" restart="on-failure" max_restarts="20">
    <task name="console" rate_hz="10">
      <component name="monitor" type="LoopMonitor"/>
    </task>
  </process>
  <wiring file="closed-loop.wiring.xml"/>
  <connect from="scorer.score" to="monitor.score"/>
  <connect from="modes.status" to="monitor.mode_status"/>
</deployment>
