<?xml version="1.0"?>
<!-- The closed loop in one process on simulated time: the plant and the reaction-wheel loop on the
     13 kHz task (as the ACS DSP holds the fast loop next to its sensors), observing modes, pivot
     and elevation on the 120 Hz frame task. Run a scenario with
       gondola run deploy/sim.xml, with a scenario of sim/scenarios/ (see README.md)
     (scenarios in sim/scenarios/). -->
<deployment name="sim" domain="42" qos="qos.xml">
  <process name="sim">
    <task name="fast" rate_hz="13000" priority="80">
      <component name="plant" type="GondolaPlant"/>
      <component name="az" type="ReactionWheelLoop">
        <!-- The pivot reads Pi_RW at its frame rate, as in sim-distributed.xml (the same graph). -->
        <param name="telemetry_every_n">108</param>
      </component>
      <component name="scorer" type="ClosedLoopScorer"/>
    </task>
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

  <!-- every connection: the closed loop's graph, shared with sim-distributed.xml -->
  <wiring file="closed-loop.wiring.xml"/>
</deployment>
