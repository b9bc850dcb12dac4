<!-- expect: broken-scenarios/mode_typo.xml:3: <command>: mode="sine-scan" is not a mode; expected stop, goto, sine_scan or science_scan -->
<scenario name="x" duration_s="10">
  <command t_s="0.5" mode="sine-scan" center_az_deg="196" amplitude_deg="45" accel_dps2="0.8" el_deg="40"/>
</scenario>
