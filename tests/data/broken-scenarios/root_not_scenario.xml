<!-- expect: broken-scenarios/root_not_scenario.xml:2: <deployment>: the root element must be <scenario> -->
<deployment name="x"/>
