<?xml version="1.0"?>
<!-- The pointing solution's bar (docs/pointing.md): 20 minutes of the science scan with the
     pointing solution built from the sensors (gyros with bias and bias instability, two star
     cameras, encoders) and a wind-shear torque on the gondola. -->
<scenario name="science-scan-wind" duration_s="1200">
  <description>The science scan of science-scan.xml for 20 minutes, with a random wind torque of 5 N m RMS correlated over 30 s (a first-order Gauss-Markov process: its spectrum falls as 1/f^2 above 5 mHz; estimate) on the gondola; the modes steer on the pointing solution from gyros and star cameras.</description>
  <param component="sky" name="start_utc_unix_s" value="1420186100"/>
  <param component="plant" name="az_initial_deg" value="55.7"/>
  <param component="plant" name="el_initial_deg" value="22.7"/>
  <param component="plant" name="wind_torque_rms_nm" value="5"/>
  <param component="hwp" name="start_day" value="1.5"/>
  <command t_s="1" mode="science_scan"/>
</scenario>
