<?xml version="1.0"?>
<!-- Limits the ground station shows and alarms on (the limits file that gondola ground is given):
     yellow and red bands per channel "topic:member"; a level is left only once the value is
     `hysteresis` back inside its bound. Values from the control system's own bars
     (docs/control-system.md): the az rate error that the scan must hold, the reaction wheel's
     speed range, the elevation drive's stroke. -->
<limits>
  <limit channel="tlm/az/telemetry:rate_error_dps" yellow_low="-0.1" yellow_high="0.1" red_low="-0.5" red_high="0.5"
         hysteresis="0.02" unit="deg/s"/>
  <limit channel="tlm/el/status:angle_deg" yellow_low="15" yellow_high="55" red_low="11.6" red_high="56.4"
         hysteresis="0.2" unit="deg"/>
  <limit channel="tlm/pointing/solution:az_sigma_arcmin" yellow_high="1" red_high="5" hysteresis="0.1" unit="arcmin"/>
</limits>
