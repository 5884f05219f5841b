<?xml version="1.0" encoding="UTF-8" ?>
<!--
  A Fast DDS program joining a skyweave hub run on this host (dds.discovery hubs, the default of
  skyweave swarm), where the run's processes join no multicast group and listen for discovery on
  127.0.0.1 only, participant p of domain d on port 7400 + 250 d + 10 + 2 p (p = 0 env, 1 bs,
  2 .. N + 1 uav 1 .. N, N + 2 launcher). A multicast participant never hears of them.

  Use: FASTRTPS_DEFAULT_PROFILES_FILE=configs/dds/fastdds_join_hubs.xml your_fastdds_program,
  on the run's domain (skyweave swarm prints it on stderr at its start; run.json has it). To make
  the run wait for the program before its first slot, start the run with dds.extra_readers set
  (docs/protocol.md, "Extra readers"). skyweave record needs none of this: it reads the domain
  and discovery from the run directory and joins the hubs by itself.

  - initialPeersList: 127.0.0.1 without a port means the discovery ports of participant ids
    0 to maxInitialPeersRange - 1: 120 covers a run of 117 UAVs; raise it for more.
  - participantID 100: this participant's ports (discovery 7400 + 250 d + 210, data + 211) are
    none of the run's (ids 0 to N + 2, so up to 97 UAVs). Left to Fast DDS, the id is the first
    free one, which can be a run process's that has not bound its ports yet (that process then
    stops: its ports are taken). A second such program needs another id (101, ...).
  - metatrafficUnicastLocatorList: it listens for discovery on 127.0.0.1, where the run's
    processes answer it.
  - UDPv4 only: the run's shared-memory transport would do, but its data-sharing and segments
    are not needed by a reader on the side.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>join_hubs_udpv4</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>120</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="join_skyweave_hubs" is_default_profile="true">
      <rtps>
        <participantID>100</participantID>
        <userTransports>
          <transport_id>join_hubs_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
