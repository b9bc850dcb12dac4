<?xml version="1.0"?>
<!-- The limits of deploy/limits.xml plus one the dashboard test (dashboard.test.mjs) can trip by
     command: the modes' elevation request, which follows a sine_scan command's el_deg at once
     (the drive itself then moves at 0.2 deg/s, too slowly for a test). The scenario scans at
     40 deg; the test commands 48 (inside the science range 20..50, so the modes accept it) and
     then 40 again. It is the limits file of the ground in tests/integration/ground_station_test.cpp. -->
<limits>
  <limit channel="tlm/az/telemetry:rate_error_dps" yellow_low="-0.1" yellow_high="0.1" red_low="-0.5" red_high="0.5"
         hysteresis="0.02" unit="deg/s"/>
  <limit channel="tlm/el/status:angle_deg" yellow_low="15" yellow_high="55" red_low="11.6" red_high="56.4"
         hysteresis="0.2" unit="deg"/>
  <limit channel="tlm/pointing/solution:az_sigma_arcmin" yellow_high="1" red_high="5" hysteresis="0.1" unit="arcmin"/>
  <limit channel="tlm/modes/status:el_request_deg" yellow_high="44" red_high="46" hysteresis="0.5" unit="deg"/>
</limits>
