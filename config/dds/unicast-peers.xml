<?xml version="1.0" encoding="UTF-8"?>
<!-- Beyond loopback: for containers on a bridge network and hosts that cannot share 127.0.0.1.
     DDS uses one chosen interface and finds its peers by unicast (no multicast, which bridge
     networks and many Wi-Fi networks drop). Cyclone expands the environment variables:
       SHERLOCK_DDS_INTERFACE  interface name or address to use, e.g. eth0 or 10.0.0.2
       SHERLOCK_DDS_PEER       host name or address of the other side (for the client: the
                               daemon; for the daemon: a client host, or its own address when
                               clients find it first)
     Both sides list each other (or one side lists the other: discovery is answered by unicast
     to whoever sent it). Ports: 7400 + 250 x domain (+ 10 + 2 x participant index), UDP. -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="${SHERLOCK_DDS_INTERFACE}"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers><Peer address="${SHERLOCK_DDS_PEER}"/></Peers>
    </Discovery>
    <Internal>
      <NackDelay>1ms</NackDelay>
      <PreEmptiveAckDelay>1ms</PreEmptiveAckDelay>
      <HeartbeatInterval min="1ms" minsched="5ms">20ms</HeartbeatInterval>
    </Internal>
  </Domain>
</CycloneDDS>
