<?xml version="1.0" encoding="UTF-8" ?>
<!--
  UDP only: every participant talks over UDPv4 alone, with Fast DDS's shared-memory transport and
  data sharing off, so a run creates no /dev/shm/fastrtps_* or fast_datasharing_* segment. For
  containers or hosts whose /dev/shm is small or not shared, and to measure the UDP path alone.

  Use: give its path to skyweave swarm (or collect, or a role program) with the dds-profile
  option (docs/commands.md; an XML comment cannot hold the option's two dashes), or set
    FASTRTPS_DEFAULT_PROFILES_FILE=configs/dds/udp_only.xml skyweave swarm

  Keep dds.transport at default: the run then takes this profile's transports (shm or udp would
  replace them). Hub discovery (dds.discovery auto) still applies: it runs over UDP.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>skyweave_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="skyweave_udp_only" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>skyweave_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Data sharing is a same-host path of its own, beside the transports: off as well. -->
    <data_writer profile_name="skyweave_udp_only_writer" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="skyweave_udp_only_reader" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>
