<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS on this machine only: the loopback interface, no multicast,
  127.0.0.1 the only peer; participant indices are chosen automatically so
  that unicast discovery finds the other processes (up to ten per domain).
  MBA's tests use the same settings (src/net/loopback_config.cpp).

    export CYCLONEDDS_URI=file://$PWD/tools/cyclonedds-loopback.xml

  ROS 2 nodes on rmw_cyclonedds_cpp read the same variable (docs/ROS2.md).
-->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
