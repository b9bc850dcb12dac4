<?xml version="1.0"?>
<!-- The short soak of `make test` (tests/soak/soak_test.cpp): 330 s of the canonical scan across
     two hosts, ten faults of every kind, each process killed once. The four that cut the control
     loop (acs stopped, the link down, pcm and acs killed) come 75 s apart: after each the scan
     takes 20-45 s (measured) to rejoin its profile and the az rate error must then stay under the
     bar for a whole 10 s window before the next one. Between them, faults the loop should not
     notice, whose effect on the error (if any) counts against the fault before them. Stopping pcm
     is left to the one-hour soak (hour.xml): a fifth fault that cuts the loop would need another
     75 s of `make test`. -->
<faults name="short" settle_s="5">
  <fault t_s="25"  kind="stop" process="acs" for_s="2"/>
  <fault t_s="40"  kind="rogue" count="40"/>
  <fault t_s="60"  kind="packet_loss" percent="10" for_s="20"/>
  <fault t_s="100" kind="link_down" for_s="3"/>
  <fault t_s="115" kind="kill" process="monitor"/>
  <fault t_s="135" kind="packet_loss" percent="20" for_s="10"/>
  <fault t_s="175" kind="kill" process="pcm"/>
  <fault t_s="190" kind="stop" process="monitor" for_s="2"/>
  <fault t_s="250" kind="kill" process="acs"/>
  <fault t_s="265" kind="rogue" count="20"/>
</faults>
