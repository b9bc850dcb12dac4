<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS QoS profiles used by gondola's DDS bridge (runtime/dds). Names are fixed:
     gondola_participant, gondola_sampled_{writer,reader}, gondola_command_{writer,reader}. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- UDPv4 only, within a host too. With Fast DDS's built-in pair (shared memory + UDP), 2.9.1
         sent every sample between two processes of one host twice, once over each (strace of a
         bridge: a sendto to 127.0.0.1 and a shared-memory push per sample; both receive threads
         busy on the reader's side), which doubled the work of both bridges: at 13 kHz the
         writer's bridge fell behind and samples were lost (`gondola bench latency`,
         docs/real-time.md). UDP alone was as fast (ping-pong half round trip p50 64.5 us vs
         65.5 us over shared memory alone), reaches other hosts and other vendors, and leaves
         nothing in /dev/shm. The receive buffer holds ~80 ms of a 13 kHz stream (the kernel
         doubles it; net.core.rmem_max caps it). -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>gondola_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>1048576</sendBufferSize>
        <receiveBufferSize>1048576</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="gondola_participant">
      <rtps>
        <userTransports><transport_id>gondola_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- A dead participant is noticed only when its own lease expires (20 s by default),
                 but a process stopped for longer than the lease (SIGSTOP, a hung host) is dropped by
                 the others while it drops none of them, and Fast DDS 2.9.1 never matches the two
                 again (docs/platform-notes.md): 5 s, longer than the soak's freezes and link
                 outages. Safety never waits for it: inputs go stale in 50-100 ms, and heartbeats
                 (4 Hz) tell the ground within a second. -->
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Sampled state (rates, requests, encoders, telemetry): best effort, keep last, over UDP.
         No data-sharing: a restarted reader attaching to a 13 kHz writer's
         data-sharing segment aborted inside Fast DDS 2.9.1 (ReaderPool::init_shared_segment
         assertion) in a launcher test here; the write it would save (~10 µs) is on the bridge
         thread, never on a periodic task. -->
    <data_writer profile_name="gondola_sampled_writer">
      <!-- Deep enough for a 13 kHz port between two bridge polls, with margin for jitter. -->
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <!-- 1024 samples: 79 ms of a 13 kHz stream, as much as the writer's tap holds, so that the
         reading bridge held off its CPU for a while (the host's pauses, a busy machine) loses
         nothing. Deeper than 400 needs the resource limits too (max_instances 1: unkeyed types;
         docs/platform-notes.md). -->
    <data_reader profile_name="gondola_sampled_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- Commands, acknowledgements, events: reliable, short heartbeat, no data-sharing
         (reliable + data-sharing lost 7-98 % of a 13 kHz stream: docs/platform-notes.md).
         Writers keep their history for late-joining TRANSIENT_LOCAL readers: a ground
         commander's acknowledgement reader may be matched by the component's side only after
         the answer was written.
         The bridge's own readers stay VOLATILE, so nothing is ever replayed to a component. -->
    <data_writer profile_name="gondola_command_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><nanosec>20000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="gondola_command_reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>
