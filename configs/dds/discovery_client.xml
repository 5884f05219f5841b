<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Discovery-server client: every participant finds the others through one Fast DDS discovery
  server instead of multicast, for hosts or networks without multicast (several hosts, cloud
  VMs, docker networks). Start the server first, with the GUID prefix this file names (the one
  of server id 0):
    fast-discovery-server -i 0 -l 127.0.0.1 -p 11811
  For several hosts put the server's reachable address in <address> below and start the server
  with -l on that address.

  Use: give its path to skyweave swarm (or collect, or a role program) with the dds-profile
  option (docs/commands.md; an XML comment cannot hold the option's two dashes), or set
    FASTRTPS_DEFAULT_PROFILES_FILE=configs/dds/discovery_client.xml skyweave swarm
  dds.discovery auto then keeps this profile's discovery (no hubs); dds.discovery hubs or a
  dds.discovery_server would replace it. dds.discovery_server HOST:PORT does the same as this
  file without one; the file is the place for what that key does not cover (several servers,
  a server of another id, lease and announcement periods).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="skyweave_discovery_client" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
