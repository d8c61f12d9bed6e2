<?xml version="1.0" encoding="UTF-8"?>
<!-- DDS Security on loopback: authentication, access control and encryption with the Debian
     plugins (the loader needs no <Library> entries). Cyclone expands:
       SHERLOCK_PKI_DIR       folder made by scripts/make-test-pki (or your own PKI, same names)
       SHERLOCK_DDS_IDENTITY  daemon, client or restricted: <name>_cert.pem, <name>_key.pem and
                              <name>_permissions.p7s in that folder
     Only participants with a certificate of the CA and permissions signed by it take part; a
     participant without security never matches; permissions decide who may publish queries or
     frames. The handshake costs start-up time: a fresh `sherlock status` took 0.66 s
     with security against 0.16 s without (+0.50 s, median of 5; tests/deploy/security_test
     prints it; DDS-NOTES.md says 330-400 ms before the first match). For another network, combine this <Security> block with the
     <General> and <Discovery> of unicast-peers.xml. -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
    <Internal>
      <NackDelay>1ms</NackDelay>
      <PreEmptiveAckDelay>1ms</PreEmptiveAckDelay>
      <HeartbeatInterval min="1ms" minsched="5ms">20ms</HeartbeatInterval>
    </Internal>
    <Security>
      <Authentication>
        <IdentityCA>file:${SHERLOCK_PKI_DIR}/ca.pem</IdentityCA>
        <IdentityCertificate>file:${SHERLOCK_PKI_DIR}/${SHERLOCK_DDS_IDENTITY}_cert.pem</IdentityCertificate>
        <PrivateKey>file:${SHERLOCK_PKI_DIR}/${SHERLOCK_DDS_IDENTITY}_key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <PermissionsCA>file:${SHERLOCK_PKI_DIR}/ca.pem</PermissionsCA>
        <Governance>file:${SHERLOCK_PKI_DIR}/governance.p7s</Governance>
        <Permissions>file:${SHERLOCK_PKI_DIR}/${SHERLOCK_DDS_IDENTITY}_permissions.p7s</Permissions>
      </AccessControl>
    </Security>
  </Domain>
</CycloneDDS>
