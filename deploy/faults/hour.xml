<?xml version="1.0"?>
<!-- The one-hour soak (docs/soak.md): from 30 s on, a fault every 150 s (plus up to 20 s drawn
     from the seed), each pass through these nine in a fresh order: 24 faults in 3600 s. -->
<faults name="hour" settle_s="10">
  <cycle from_s="30" every_s="150" jitter_s="20" seed="2026">
    <fault kind="kill" process="pcm"/>
    <fault kind="kill" process="acs"/>
    <fault kind="kill" process="monitor"/>
    <fault kind="stop" process="pcm" for_s="2"/>
    <fault kind="stop" process="acs" for_s="2"/>
    <fault kind="stop" process="monitor" for_s="2"/>
    <fault kind="link_down" for_s="3"/>
    <fault kind="packet_loss" percent="20" for_s="10"/>
    <fault kind="rogue" count="40"/>
  </cycle>
</faults>
