<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 for the SIL bench: loopback only, no multicast, unicast
     discovery to localhost; ParticipantIndex auto with MaxAutoParticipantIndex
     raised to 32. Why each setting: docs/sil.md, "Cyclone DDS configuration".
     Used through CYCLONEDDS_URI=file://...; the domain id comes from the
     processes' command line so that parallel tests never meet. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers><Peer address="localhost"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
