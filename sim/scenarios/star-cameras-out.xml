<?xml version="1.0"?>
<!-- A sensor failure in closed loop (docs/pointing.md): both star cameras give no solution for ten
     minutes of a science scan, then come back. The DGPS's azimuth keeps the solution within a
     few tenths of an arcminute (its 0.1 deg fixes at 5 Hz, averaged by the filter with the gyros);
     the scan goes on; the first star camera fixes after the outage bring it back to its usual. -->
<scenario name="star-cameras-out" duration_s="1200">
  <description>The science scan of science-scan.xml for 20 minutes; both star cameras fail from 300 s to 900 s (no solution), then work again.</description>
  <param component="sky" name="start_utc_unix_s" value="1420186100"/>
  <param component="plant" name="az_initial_deg" value="55.7"/>
  <param component="plant" name="el_initial_deg" value="22.7"/>
  <param component="hwp" name="start_day" value="1.5"/>
  <command t_s="1" mode="science_scan"/>
  <param t_s="300" component="plant" name="star_camera_0_enabled" value="false"/>
  <param t_s="300" component="plant" name="star_camera_1_enabled" value="false"/>
  <param t_s="900" component="plant" name="star_camera_0_enabled" value="true"/>
  <param t_s="900" component="plant" name="star_camera_1_enabled" value="true"/>
</scenario>
