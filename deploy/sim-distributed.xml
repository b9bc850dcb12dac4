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
  <process name="pcm" host="fc" restart="never">
    <task name="frame" rate_hz="120" priority="60">
      <component name="sky" type="SkyClock"/>
      <component name="scenario" type="ScenarioPlayer"/>
      <component name="modes" type="ObservingModes"/>
      <component name="pivot" type="PivotLoop"/>
      <component name="el" type="ElevationDrive"/>
    </task>
  </process>
  <process name="monitor" host="ground" restart="on-failure" max_restarts="3">
    <task name="console" rate_hz="10">
      <component name="monitor" type="LoopMonitor"/>
    </task>
  </process>

  <!-- azimuth -->
  <connect from="plant.gyro" to="az.gyro"/>
  <connect from="modes.az_rate_request" to="az.rate_request" stale_ms="50"/>
  <connect from="az.rw_command" to="plant.rw_command"/>
  <connect from="plant.rw_state" to="pivot.rw_state" stale_ms="100"/>
  <connect from="az.telemetry" to="pivot.az_loop" stale_ms="100"/>
  <connect from="modes.az_rate_request" to="pivot.rate_request"/>
  <connect from="pivot.pivot_command" to="plant.pivot_command" stale_ms="100"/>
  <!-- observing modes -->
  <connect from="plant.pointing" to="modes.pointing"/>
  <connect from="sky.sky" to="modes.sky"/>
  <connect from="scenario.mode_command" to="modes.command"/>
  <connect from="modes.ack" to="scenario.mode_ack"/>
  <!-- elevation -->
  <connect from="modes.el_request" to="el.request"/>
  <connect from="plant.encoders" to="el.encoders" stale_ms="100"/>
  <connect from="el.pulse_command" to="plant.el_command" stale_ms="100"/>
  <!-- scoring, next to the plant -->
  <connect from="plant.truth" to="scorer.truth"/>
  <connect from="plant.gyro" to="scorer.gyro"/>
  <connect from="modes.az_rate_request" to="scorer.az_request"/>
  <connect from="modes.status" to="scorer.mode_status"/>
  <connect from="modes.el_request" to="scorer.el_request"/>
  <connect from="el.status" to="scorer.el_status"/>
  <!-- the operator's console -->
  <connect from="scorer.score" to="monitor.score"/>
  <connect from="modes.status" to="monitor.mode_status"/>

  <!-- telemetry for the ground (decimated) -->
  <telemetry port="az.telemetry" rate_hz="10"/>
  <telemetry port="pivot.telemetry" rate_hz="10"/>
  <telemetry port="el.status" rate_hz="5"/>
  <telemetry port="modes.status" rate_hz="5"/>
  <telemetry port="plant.truth" rate_hz="10"/>
</deployment>
