<?xml version="1.0"?>
<!-- sine-scan-short on a busy host, on simulated time: what this VM did to the distributed
     deployment while its host took the CPUs away (gondola bench steal, 5 ms at a random point of
     every 40 ms on each CPU: 12.5 % of the 13 kHz releases lost), so that what it does to the loop
     can be replayed exactly. The 13 kHz task and the 120 Hz frame are held back the same way; the
     120 Hz links between them (DDS between acs and pcm) are 0.3 ms late plus up to 8 ms of jitter
     (measured under that load: age p50 0.3-0.5 ms, p99 5.6-6.2 ms, max 8-10.5 ms). -->
<scenario name="sine-scan-busy-host" duration_s="80">
  <description>The canonical scan from its left end, with the 13 kHz and 120 Hz tasks stalled 5 ms in every 40 ms and the links between them up to 8 ms late.</description>
  <param component="plant" name="el_initial_deg" value="40"/>
  <param component="plant" name="az_initial_deg" value="151"/>
  <param component="scorer" name="warmup_half_scans" value="1"/>
  <command t_s="0.5" mode="sine_scan" center_az_deg="196" amplitude_deg="45" accel_dps2="0.8" el_deg="40"/>
  <stall task="fast" every_ms="40" for_ms="5" seed="1"/>
  <stall task="frame" every_ms="40" for_ms="5" seed="2"/>
  <!-- pcm -> acs -->
  <delay to="az.rate_request" latency_ms="0.3" jitter_ms="8" seed="11"/>
  <delay to="plant.pivot_command" latency_ms="0.3" jitter_ms="8" seed="12"/>
  <delay to="plant.el_command" latency_ms="0.3" jitter_ms="8" seed="13"/>
  <!-- acs -> pcm -->
  <delay to="pivot.rw_state" latency_ms="0.3" jitter_ms="8" seed="21"/>
  <delay to="pivot.az_loop" latency_ms="0.3" jitter_ms="8" seed="22"/>
  <delay to="pointing.gyro" latency_ms="0.3" jitter_ms="8" seed="23"/>
  <delay to="pointing.encoders" latency_ms="0.3" jitter_ms="8" seed="25"/>
  <delay to="el.encoders" latency_ms="0.3" jitter_ms="8" seed="24"/>
</scenario>
