<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Eclipse Cyclone DDS joining a skyweave run on this host, whatever its discovery: hubs (the
  default of skyweave swarm: no multicast, fixed ports on 127.0.0.1) or simple (multicast).

  Use:
    CYCLONEDDS_URI=file://$PWD/configs/dds/cyclone_join.xml your_cyclone_program
  with the run's domain (skyweave swarm prints it on stderr at its start; run.json has it as
  dds.domain) and, so that the run waits for the program before its first slot, the run started
  with dds.extra_readers set (docs/protocol.md, "Extra readers").

  - Interfaces: loopback and the host's own. The hub participants announce only 127.0.0.1, which
    Cyclone accepts only on a loopback interface of its own ("no unicast address" otherwise); Fast
    DDS's data locators are the host's addresses, which need the other.
  - Peers: 127.0.0.1 without a port means the discovery ports of participant indices 0 to
    MaxAutoParticipantIndex (7400 + 250 d + 10 + 2 p on domain d). A hub run of N UAVs uses 0 to
    N + 2 (env, bs, uav 1..N, launcher), so 0 to 119 covers 117 UAVs; raise it for more (or list
    each port: <Peer address="127.0.0.1:7660"/>).
  - This program takes the first free index itself (ParticipantIndex auto), beyond the run's.
  - Multicast stays on where the interface has it: a simple-discovery run is found by multicast.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
