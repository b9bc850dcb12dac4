<?xml version="1.0"?>
<!-- A DGPS dropout in closed loop (docs/pointing.md): no DGPS azimuth for ten minutes of a
     science scan. The star cameras' fixes at the turn-arounds carry the solution alone. -->
<scenario name="dgps-out" duration_s="1200">
  <description>The science scan of science-scan.xml for 20 minutes; the DGPS loses lock from 300 s to 900 s, then has it again.</description>
  <param component="sky" name="start_utc_unix_s" value="1420186100"/>
  <param component="plant" name="az_initial_deg" value="55.7"/>
  <param component="plant" name="el_initial_deg" value="22.7"/>
  <param component="hwp" name="start_day" value="1.5"/>
  <command t_s="1" mode="science_scan"/>
  <param t_s="300" component="plant" name="dgps_enabled" value="false"/>
  <param t_s="900" component="plant" name="dgps_enabled" value="true"/>
</scenario>
