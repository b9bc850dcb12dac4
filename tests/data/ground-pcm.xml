<?xml version="1.0"?>
<!-- The ground tools' test deployment (tests/integration/ground_tools_test.cpp): run only process
     pcm (observing modes, pivot loop); the test itself plays the plant by writing plant.pointing
     (an ideal-knowledge deployment: the modes read the pointing the test writes). -->
<deployment name="ground-pcm" domain="186" ideal_knowledge="true">
  <process name="pcm">
    <task name="frame" rate_hz="120">
      <component name="modes" type="ObservingModes"/>
      <component name="pivot" type="PivotLoop"/>
    </task>
  </process>
  <process name="acs">
    <task name="fast" rate_hz="13000">
      <component name="plant" type="GondolaPlant"/>
    </task>
  </process>
  <connect from="plant.pointing" to="modes.pointing"/>
  <telemetry port="modes.az_rate_request" rate_hz="40"/>
</deployment>
