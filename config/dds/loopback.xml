<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback only: the default of sherlockd, the client library and every test (the same XML is
     built in as sherlock::dds::LoopbackConfigXml()). Nothing leaves 127.0.0.1; no multicast.
     Use it when the daemon and its clients share a network namespace (one host, or containers
     with network_mode "service:sherlockd"). -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- the default of 9 makes a tenth process on the domain fail to start -->
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
    <Internal>
      <!-- discovery in 3-4 ms instead of 12 ms (DDS-NOTES.md): all three together -->
      <NackDelay>1ms</NackDelay>
      <PreEmptiveAckDelay>1ms</PreEmptiveAckDelay>
      <HeartbeatInterval min="1ms" minsched="5ms">20ms</HeartbeatInterval>
    </Internal>
  </Domain>
</CycloneDDS>
