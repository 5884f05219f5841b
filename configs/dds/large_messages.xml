<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Large messages: room for the policy broadcasts of training runs (a Policy sample is some 20 KB
  for layered, 50 KB for bo_maddpg with its critic; the BS writes one per UAV at every sync
  point) and the experience reports. Fast DDS's defaults size the shared-memory segment of a participant at
  512 KiB, which N policies of 50 KB in flight fill from N = 10 on, and leave UDP sockets at the
  kernel's default buffers (net.core.rmem_default, 208 KiB here), where a burst of 64 KB fragments
  overflows and waits for a repair. This profile keeps both transports (shared memory first, as
  Fast DDS's builtin ones) and enlarges them:
    shared memory  4 MiB segment, 1024 messages per port queue
    UDPv4          4 MiB send and receive buffers, on the transport and on the participant
  The kernel caps socket buffers at net.core.wmem_max and net.core.rmem_max (4 MiB on the
  development VM; raise them with sysctl -w net.core.rmem_max=4194304 where they are lower).
  A starting point to measure against (skyweave bench swarm, summary.json slot latency), not a
  setting measured to be faster.

  Use: give its path to skyweave swarm (or collect, or a role program) with the dds-profile
  option (docs/commands.md; an XML comment cannot hold the option's two dashes), or set
    FASTRTPS_DEFAULT_PROFILES_FILE=configs/dds/large_messages.xml skyweave swarm
  Keep dds.transport at default, which takes this profile's transports (shm or udp would replace
  them with Fast DDS's default-sized ones).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>skyweave_shm_large</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
        <port_queue_capacity>1024</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>skyweave_udpv4_large</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="skyweave_large_messages" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>skyweave_shm_large</transport_id>
          <transport_id>skyweave_udpv4_large</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
      </rtps>
    </participant>
  </profiles>
</dds>
