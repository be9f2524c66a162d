<?xml version="1.0" encoding="UTF-8"?>
<!--
  DDS Security for a deployment: only participants with an identity certificate from the
  deployment's CA, and a permissions document signed by its permissions CA, take part;
  everything they exchange is signed and encrypted. Added to cyclonedds-multihost.xml by
  deploy/bin/bikeofc-launch when BIKEOFC_SECURITY_DIR is set; that directory holds one
  host's bundle as deploy/make-security writes it (identity CA, permissions CA,
  governance, and the host's certificate, key and permissions). The three plugins ship
  with Debian's libddsc0debian (found by name in /usr/lib/<arch>/libddsc0debian/).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <Security>
      <Authentication>
        <Library path="dds_security_auth" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:${BIKEOFC_SECURITY_DIR}/identity_ca.pem</IdentityCA>
        <IdentityCertificate>file:${BIKEOFC_SECURITY_DIR}/identity.pem</IdentityCertificate>
        <PrivateKey>file:${BIKEOFC_SECURITY_DIR}/identity_key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="dds_security_ac" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:${BIKEOFC_SECURITY_DIR}/permissions_ca.pem</PermissionsCA>
        <Governance>file:${BIKEOFC_SECURITY_DIR}/governance.p7s</Governance>
        <Permissions>file:${BIKEOFC_SECURITY_DIR}/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="dds_security_crypto" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
