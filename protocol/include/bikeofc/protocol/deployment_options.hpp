#pragma once
// The command-line options that name a deployment, the same in bikeofc-coordinator,
// bikeofc-worker and the `bikeofc` clients (submit, status, cancel, workers). Header-only:
// included by programs that link CLI11; the protocol library itself does not.

#include <CLI/CLI.hpp>
#include <string>

#include "bikeofc/protocol/deployment.hpp"

namespace bikeofc::protocol {

struct DeploymentOptions {
  std::string name;  // --deployment; empty: not given
  int domain = -1;   // --domain; -1: not given
};

struct DeploymentOptionHandles {
  CLI::Option* deployment;
  CLI::Option* domain;
};

/// Adds --deployment NAME and --domain N to `command`.
inline DeploymentOptionHandles add_deployment_options(CLI::App& command,
                                                      DeploymentOptions& options) {
  DeploymentOptionHandles handles{};
  handles.deployment = command.add_option(
      "--deployment", options.name,
      "The deployment (settings in /etc/bikeofc/NAME.env unless --domain is given); default: "
      "$BIKEOFC_DEPLOYMENT, $BIKEOFC_ENV, ~/.config/bikeofc/default.env (deploy/README.md)");
  handles.domain =
      command
          .add_option(
              "--domain", options.domain,
              "DDS domain id (default: the deployment's; alone: the deployment \"default\")")
          ->check(CLI::Range(0, 232));
  return handles;
}

/// resolve_deployment (deployment.hpp) with what the options gave.
/// @throws std::invalid_argument (exit 2) when no deployment is named, saying how to name one.
inline Deployment resolve_deployment(const DeploymentOptions& options) {
  DeploymentChoice choice;
  if (!options.name.empty()) choice.name = options.name;
  if (options.domain >= 0) choice.domain = options.domain;
  return resolve_deployment(choice);
}

/// The warning a service logs at start when it runs on Cyclone DDS's defaults (no
/// CYCLONEDDS_URI, no environment file): every network interface, multicast discovery and no
/// DDS Security, so that anyone on the network can steer it; nothing when it is configured.
inline std::string default_network_warning(const Deployment& deployment) {
  if (!deployment.dds_uri.empty()) return {};
  return "WARNING: no DDS configuration (CYCLONEDDS_URI is unset): Cyclone DDS's defaults serve "
         "every network interface with multicast discovery and no DDS Security, so anyone on "
         "the network can submit, cancel, read every result and take jobs (deploy/README.md, "
         "\"What an outsider can do\"). On one machine set "
         "CYCLONEDDS_URI=file://<source>/deploy/cyclonedds-loopback.xml; across hosts install "
         "with deploy/install-host --security";
}

}  // namespace bikeofc::protocol
