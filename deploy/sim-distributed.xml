<?xml version="1.0"?>
<!-- The flight-like partition, on real time across OS processes over DDS:
     acs      the 13 kHz reaction-wheel loop next to what it senses and drives (the plant, here),
              as SPIDER's ACS DSP holds the fast loop; the scorer sees every gyro sample;
     pcm      the flight computer's 120 Hz frame: observing modes, pivot and elevation;
     monitor  a console for the operator: the live score and the health of every process.
     Every connection between two processes is a DDS topic named after its output port.
     Start it all on one machine with: gondola launch deploy/sim-distributed.xml. Each process
     names the computer it belongs on (acs: the ACS, pcm: the flight computer fc, monitor: the
     ground); on separate machines each starts its own share (gondola launch, option host; see README.md and
     docs/two-hosts.md). -->
<deployment name="sim-distributed" domain="42" qos="qos.xml">
  <process name="acs" host="acs" restart="never">
    <task name="fast" rate_hz="13000" priority="80" cpu="1">
      <component name="plant" type="GondolaPlant"/>
      <component name="az" type="ReactionWheelLoop">
        <!-- The pivot reads Pi_RW at its frame rate: 13000 / 108 = 120.4 Hz over DDS, not 13 kHz. -->
        <param name="telemetry_every_n">108</param>
      </component>
      <component name="scorer" type="ClosedLoopScorer"/>
    </task>
  </process>
  <!-- A flight computer that fails is started again (after 0.5 s, doubling to 8 s), with every
       component in safe: the modes ask the wheel loop for 0 deg/s in stop, pivot and elevation
       drives idle, until the ground resumes them (gondola resume modes pivot el ...) and commands. -->
  <process name="pcm" host="fc" restart="on-failure" max_restarts="3">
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
  <process name="monitor" host="ground" restart="on-failure" max_restarts="3">
    <task name="console" rate_hz="10">
      <component name="monitor" type="LoopMonitor"/>
    </task>
  </process>

  <!-- the closed loop's graph, shared with sim.xml; links between processes are DDS topics -->
  <wiring file="closed-loop.wiring.xml"/>
  <!-- the operator's console, on the ground only -->
  <connect from="scorer.score" to="monitor.score"/>
  <connect from="modes.status" to="monitor.mode_status"/>
</deployment>
