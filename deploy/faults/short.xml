<?xml version="1.0"?>
<!-- The short soak of `make test` (tests/soak/soak_test.cpp): 300 s of the canonical scan across
     two hosts, ten faults of every kind, each process killed once and stopped once. The five that
     cut the control loop (acs or pcm stopped or killed, the link down) come about a minute apart:
     after each, the scan takes up to a half-scan to rejoin its profile, and the az rate error is
     measured outside their windows. Between them, a fault the loop should not notice, whose effect
     on the error (if any) counts against the fault before it. -->
<faults name="short" settle_s="5">
  <fault t_s="25"  kind="stop" process="pcm" for_s="2"/>
  <fault t_s="38"  kind="rogue" count="40"/>
  <fault t_s="85"  kind="link_down" for_s="3"/>
  <fault t_s="100" kind="kill" process="monitor"/>
  <fault t_s="145" kind="kill" process="pcm"/>
  <fault t_s="160" kind="packet_loss" percent="20" for_s="10"/>
  <fault t_s="205" kind="stop" process="acs" for_s="2"/>
  <fault t_s="215" kind="stop" process="monitor" for_s="2"/>
  <fault t_s="250" kind="kill" process="acs"/>
  <fault t_s="262" kind="rogue" count="20"/>
</faults>
