<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for a deployment that spans hosts: the coordinator on one
  host, workers on others, `bikeofc submit/status/cancel` anywhere. A template: the values
  come from the deployment's environment file (deploy/bikeofc.env), which
  deploy/bin/bikeofc-launch reads before it starts a process with
  CYCLONEDDS_URI=file://.../cyclonedds-multihost.xml (Cyclone expands ${NAME} and
  ${NAME:-default} from the environment when it reads this file). bikeofc-launch adds the
  discovery peers (BIKEOFC_DDS_PEERS) and, when BIKEOFC_SECURITY_DIR is set,
  cyclonedds-security.xml. Measured facts behind each setting: docs/DDS.md.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <!-- The default picks the first non-loopback interface: name it instead. -->
      <Interfaces>
        <NetworkInterface name="${BIKEOFC_DDS_INTERFACE}"/>
      </Interfaces>
      <!-- false: discovery over unicast to the peers only (clouds, routed networks);
           true: multicast discovery on the interface as well (one LAN segment). -->
      <AllowMulticast>${BIKEOFC_DDS_MULTICAST:-false}</AllowMulticast>
    </General>
    <Discovery>
      <!-- Two deployments on one network: each has its own domain id (own ports) and its own
           tag; a participant whose tag differs is ignored even on a reused domain id. The
           bikeofc programs add this same tag themselves (protocol/deployment.hpp); it is
           here for other tools run through `bikeofc-launch ENV exec`, e.g. ddsperf. -->
      <Tag>${BIKEOFC_DEPLOYMENT}</Tag>
      <!-- Unicast peer discovery only matches with a fixed participant index per process;
           indices 0 to 32, so up to 33 bikeofc processes of one deployment per host (the
           ports to open, deploy/README.md, follow from this number). -->
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <!-- How soon a worker host that dies or drops off the network is noticed and its jobs
           are given to others (Cyclone's default: 10 s). Shorter costs a little traffic;
           too short for the network's worst pauses makes healthy workers look gone
           (harmless: their jobs are re-run, results stored once). -->
      <LeaseDuration>${BIKEOFC_DDS_LEASE:-2 s}</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
