#pragma once
// A deployment: the coordinator, the workers and the clients that work together, and what
// keeps them apart from every other process on the network. Its identity is a name that
// Cyclone DDS enforces in discovery (the name is the participants' discovery tag:
// participants with another tag ignore each other, whatever their domain id) and from
// which every topic's DDS partition is derived (Deployment::partition). Every bikeofc
// process gets its Deployment from resolve_deployment (services and clients) or
// private_run_deployment (`bikeofc run`), and creates its Participant from it.
//
// Where the files are: the shipped Cyclone DDS configuration (deploy/) and the service
// binaries, for `bikeofc run`, which starts a coordinator and workers itself.

#include <dds/dds.h>

#include <optional>
#include <string>
#include <string_view>

namespace bikeofc::protocol {

struct Deployment {
  /// Letters, digits, '.', '_' and '-', at most 64 characters (check_deployment_name).
  std::string name;
  dds_domainid_t domain = 0;
  /// The Cyclone DDS configuration in CYCLONEDDS_URI syntax (files and XML fragments,
  /// comma-separated); empty: Cyclone's defaults. The Participant adds the discovery tag.
  std::string dds_uri;
  /// Where the deployment was found, for messages ("--deployment and --domain",
  /// "/etc/bikeofc/lab-a.env", ...).
  std::string source;

  /// The DDS discovery tag (<Discovery><Tag>): the name itself, so that
  /// deploy/cyclonedds-multihost.xml's ${BIKEOFC_DEPLOYMENT} tag (for tools such as
  /// ddsperf) agrees with it. A separation, not a security boundary: tags travel in clear.
  std::string discovery_tag() const { return name; }
  /// The DDS partition of every endpoint of the deployment: "bikeofc/<name>", or
  /// "bikeofc/<name>/<within>" for a partition within it (the job topic's per-worker
  /// partitions, endpoints.hpp: partition_for_worker).
  std::string partition(std::string_view within = "") const;
  /// The Cyclone configuration the Participant creates its domain with: dds_uri plus the
  /// discovery tag fragment.
  std::string cyclone_config() const;
  /// "deployment lab-a (DDS domain 17, from /etc/bikeofc/lab-a.env)".
  std::string describe() const;
};

/// What the command line said; each field overrides what the environment and the
/// deployment files say.
struct DeploymentChoice {
  std::optional<std::string> name;  // --deployment
  std::optional<int> domain;        // --domain
};

/// The deployment name used when only a domain id is given (`--domain 7`, or
/// BIKEOFC_DOMAIN without BIKEOFC_DEPLOYMENT): every process so started agrees on it.
inline constexpr const char* unnamed_deployment = "default";

/// Finds the deployment, in this order (the first that names a domain wins; a setting
/// given on the command line wins over the same setting anywhere else):
///   1. `choice`, when it gives both name and domain;
///   2. the environment file $BIKEOFC_ENV;
///   3. the name (`choice.name` or $BIKEOFC_DEPLOYMENT) with a domain from `choice.domain`
///      or $BIKEOFC_DOMAIN; or, with no domain, the name's file
///      $BIKEOFC_CONFIG_DIR/<name>.env (default /etc/bikeofc/<name>.env);
///   4. only a domain (`choice.domain` or $BIKEOFC_DOMAIN): the deployment "default";
///   5. nothing given at all: the per-user default file
///      ${XDG_CONFIG_HOME:-~/.config}/bikeofc/default.env.
/// An environment file (deploy/bikeofc.env) is read through deploy/bin/bikeofc-launch
/// (`show`), which also composes its Cyclone configuration; its settings enter this
/// process's environment unless already set there (Cyclone expands ${BIKEOFC_...} in
/// the configuration from it). dds_uri is $CYCLONEDDS_URI when set, else the file's.
/// @throws std::invalid_argument (a user error: exit 2) when no deployment is named, with
/// how to name one, or when a setting is bad (naming it and the allowed values).
Deployment resolve_deployment(const DeploymentChoice& choice);

/// A fresh private deployment for one `bikeofc run`: a random name "run-<16 hex digits>"
/// on `domain`, on loopback only (deploy/cyclonedds-loopback.xml, whatever
/// CYCLONEDDS_URI says). @throws std::runtime_error if the loopback file is missing.
Deployment private_run_deployment(dds_domainid_t domain);

/// @throws std::invalid_argument unless `name` is 1 to 64 letters, digits, '.', '_', '-'.
void check_deployment_name(const std::string& name, std::string_view setting);

/// The loopback-only configuration deploy/cyclonedds-loopback.xml, searched in:
/// $BIKEOFC_DEPLOY_DIR, <executable dir>/../share/bikeofc/deploy, the source tree's deploy/,
/// the install prefix's share/bikeofc/deploy. Empty when none exists.
std::string loopback_config_path();

/// deploy/bin/bikeofc-launch, searched like loopback_config_path. Empty when none exists.
std::string launcher_path();

/// Path of a service binary, `name` being "bikeofc-worker", "bikeofc-coordinator" or
/// "bikeofc" (whose dashboard the coordinator runs for --http): $BIKEOFC_WORKER /
/// $BIKEOFC_COORDINATOR / $BIKEOFC_CLI, then beside the running executable, then the
/// build tree, then the install prefix's bin. @throws std::runtime_error if none exists.
std::string service_binary_path(std::string_view name);

}  // namespace bikeofc::protocol
