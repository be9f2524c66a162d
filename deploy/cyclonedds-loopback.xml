<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for the embedded run (`bikeofc run`) and for tests: every
  participant on this host, over the loopback interface only. Select it with
  CYCLONEDDS_URI=file:///path/to/cyclonedds-loopback.xml (`bikeofc run` does so itself
  when CYCLONEDDS_URI is unset). Measured facts behind each setting: docs/DDS.md.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <!-- `lo` is not multicast-capable: Cyclone discovers over unicast on 127.0.0.1. -->
      <!-- No multicast on `lo`: say so, rather than have Cyclone warn at every start. -->
      <AllowMulticast>false</AllowMulticast>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
    </General>
    <Discovery>
      <!-- By default at most 9 participants per domain fit on `lo`; a run with many
           workers, a coordinator and CLI clients needs more. -->
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>64</MaxAutoParticipantIndex>
      <!-- How soon a participant that died without a goodbye (SIGKILL) is noticed: its
           readers and writers are dropped after this lease (default 10 s). -->
      <LeaseDuration>1 s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
