<!-- expect: broken/component_named_like_system_topics.xml:5: <component>: component name 'tlm' is reserved: DDS topics gondola/..., tlm/... and cmd/... are the system's own (runtime/topic_names.hpp); choose another name -->
<deployment name="broken">
  <process name="sim">
    <task name="fast" rate_hz="13000" priority="80">
      <component name="tlm" type="GondolaPlant"/>
    </task>
  </process>
</deployment>
