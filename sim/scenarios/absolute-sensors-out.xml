<?xml version="1.0"?>
<!-- Every absolute sensor lost in closed loop (docs/pointing.md): both star cameras and the DGPS
     give nothing for ten minutes of a science scan, then come back. The pointing solution coasts
     on the gyros, its uncertainty growing as the unobserved bias and the angle random walk say;
     the scan goes on; the first fixes after the outage pull the solution back. -->
<scenario name="absolute-sensors-out" duration_s="1200">
  <description>The science scan of science-scan.xml for 20 minutes; both star cameras and the DGPS fail from 300 s to 900 s (no solution), then work again.</description>
  <param component="sky" name="start_utc_unix_s" value="1420186100"/>
  <param component="plant" name="az_initial_deg" value="55.7"/>
  <param component="plant" name="el_initial_deg" value="22.7"/>
  <param component="hwp" name="start_day" value="1.5"/>
  <command t_s="1" mode="science_scan"/>
  <param t_s="300" component="plant" name="star_camera_0_enabled" value="false"/>
  <param t_s="300" component="plant" name="star_camera_1_enabled" value="false"/>
  <param t_s="300" component="plant" name="dgps_enabled" value="false"/>
  <param t_s="900" component="plant" name="star_camera_0_enabled" value="true"/>
  <param t_s="900" component="plant" name="star_camera_1_enabled" value="true"/>
  <param t_s="900" component="plant" name="dgps_enabled" value="true"/>
</scenario>
