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
    DDS's data locators are the host's addresses, which need the other. Loopback is declared
    multicast-capable: Cyclone 0.10 otherwise disables multicast altogether and, with it, takes
    the first free participant index whatever ParticipantIndex says, which may be the port of a
    run process that has not bound it yet (that process then stops: its ports are taken).
  - ParticipantIndex none: this program's own ports are arbitrary ones, never a run's, and any
    number of such programs can join; it announces itself to the peers below, which answer it.
  - Peers: 127.0.0.1 without a port means the discovery ports of participant indices 0 to
    MaxAutoParticipantIndex (7400 + 250 d + 10 + 2 p on domain d). A hub run of N UAVs uses 0 to
    N + 2 (env, bs, uav 1..N, launcher), so 0 to 119 covers 117 UAVs; raise it for more (or list
    each port: <Peer address="127.0.0.1:7660"/>).
  - Multicast: a simple-discovery run is found by multicast on the host's interface.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
    </General>
    <Discovery>
      <ParticipantIndex>none</ParticipantIndex>
      <MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
