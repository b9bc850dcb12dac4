<!-- expect: broken/truth_to_flight.xml:13: <connect>: plant.pointing is the simulation's truth, which no sensor on board measures; modes is flight software and must act on what the sensors say: connect it to the pointing solution (pointing.solution), or declare the deployment a test with perfect knowledge (<deployment ideal_knowledge="true">) -->
<deployment name="broken">
  <process name="sim">
    <task name="fast" rate_hz="13000" priority="80">
      <component name="plant" type="GondolaPlant"/>
      <component name="scorer" type="ClosedLoopScorer"/>
    </task>
    <task name="frame" rate_hz="120" priority="60">
      <component name="modes" type="ObservingModes"/>
    </task>
  </process>
  <connect from="plant.truth" to="scorer.truth"/>
  <connect from="plant.pointing" to="modes.pointing" latency_ticks="1"/>
</deployment>
