<?xml version="1.0"?>
<!-- The closed loop's graph: every connection between the plant, the azimuth loop, the pivot, the
     elevation drive, the observing modes, the half-wave plate and the scorer, and the telemetry the
     ground sees. Placed by deploy/sim.xml (one process, simulated time) and by
     deploy/sim-distributed.xml (acs, pcm and a monitor, over DDS): the two differ only in where
     each component runs. stale_ms is the limit a link between processes needs (its samples come at
     120 Hz over DDS); in one process the samples are never that old, so it changes nothing there.
     latency_ticks="1" marks every link between the 13 kHz task and the 120 Hz frame (acs and pcm
     in the distributed deployment): on simulated time each sample arrives one period of its
     writer after it was written - the frame's commands take effect at the next frame, the 13 kHz
     side's state reaches the frame 77 us late - in one process as in the lockstep of processes
     (gondola launch, option sim-time), so the two give the same numbers. Real time has DDS's own latency.
     Telemetry taps publish over DDS only, when a process runs with its bridge. -->
<wiring>
  <!-- azimuth: gyros -> RW loop -> RW drive; pivot from the RW state and the RW loop's DAC level -->
  <connect from="plant.gyro" to="az.gyro"/>
  <connect from="modes.az_rate_request" to="az.rate_request" stale_ms="50" latency_ticks="1"/>
  <connect from="az.rw_command" to="plant.rw_command"/>
  <connect from="plant.rw_state" to="pivot.rw_state" stale_ms="100" latency_ticks="1"/>
  <connect from="az.telemetry" to="pivot.az_loop" stale_ms="100" latency_ticks="1"/>
  <connect from="modes.az_rate_request" to="pivot.rate_request"/>
  <connect from="pivot.pivot_command" to="plant.pivot_command" stale_ms="100" latency_ticks="1"/>
  <!-- pointing solution from the sensors (docs/pointing.md); the modes steer on it, never on the
       plant's truth (plant.pointing), which only an ideal-knowledge deployment may connect -->
  <connect from="plant.gyro_angles" to="pointing.gyro" stale_ms="100" latency_ticks="1"/>
  <connect from="plant.star_camera_0" to="pointing.star_camera_0" latency_ticks="1"/>
  <connect from="plant.star_camera_1" to="pointing.star_camera_1" latency_ticks="1"/>
  <connect from="plant.dgps" to="pointing.dgps" latency_ticks="1"/>
  <connect from="plant.encoders" to="pointing.encoders" stale_ms="100" latency_ticks="1"/>
  <!-- observing modes -->
  <connect from="pointing.solution" to="modes.pointing"/>
  <connect from="sky.sky" to="modes.sky"/>
  <connect from="scenario.mode_command" to="modes.command"/>
  <connect from="modes.ack" to="scenario.mode_ack"/>
  <!-- half-wave plate: its schedule days come from the science scan's track point -->
  <connect from="modes.track" to="hwp.track"/>
  <!-- elevation -->
  <connect from="modes.el_request" to="el.request"/>
  <connect from="plant.encoders" to="el.encoders" stale_ms="100" latency_ticks="1"/>
  <connect from="el.pulse_command" to="plant.el_command" stale_ms="100" latency_ticks="1"/>
  <!-- scoring, next to the plant -->
  <connect from="plant.truth" to="scorer.truth"/>
  <connect from="plant.gyro" to="scorer.gyro"/>
  <connect from="modes.az_rate_request" to="scorer.az_request" latency_ticks="1"/>
  <connect from="modes.status" to="scorer.mode_status" latency_ticks="1"/>
  <connect from="modes.el_request" to="scorer.el_request" latency_ticks="1"/>
  <connect from="el.status" to="scorer.el_status" latency_ticks="1"/>
  <connect from="pointing.solution" to="scorer.pointing" latency_ticks="1"/>

  <!-- telemetry for the ground (decimated) -->
  <telemetry port="az.telemetry" rate_hz="10"/>
  <telemetry port="pivot.telemetry" rate_hz="10"/>
  <telemetry port="el.status" rate_hz="5"/>
  <telemetry port="modes.status" rate_hz="5"/>
  <telemetry port="pointing.solution" rate_hz="10"/>
  <telemetry port="plant.truth" rate_hz="10"/>
  <!-- the sky for the ground station's page: the track point, the HWP's schedule, the sun -->
  <telemetry port="modes.track" rate_hz="1"/>
  <telemetry port="hwp.status" rate_hz="1"/>
  <telemetry port="sky.sky" rate_hz="1"/>
</wiring>
