#pragma once
// Where the shipped Cyclone DDS configuration (deploy/) and the service binaries are, for
// `bikeofc run`, which starts a coordinator and workers itself.

#include <string>
#include <string_view>

namespace bikeofc::protocol {

/// The loopback-only configuration deploy/cyclonedds-loopback.xml, searched in:
/// $BIKEOFC_DEPLOY_DIR, <executable dir>/../share/bikeofc/deploy, the source tree's deploy/,
/// the install prefix's share/bikeofc/deploy. Empty when none exists.
std::string loopback_config_path();

/// Sets CYCLONEDDS_URI to the loopback configuration unless it is already set.
/// Returns the CYCLONEDDS_URI in effect afterwards (possibly empty: Cyclone's defaults).
std::string use_loopback_config_unless_set();

/// Path of a service binary, `name` being "bikeofc-worker" or "bikeofc-coordinator":
/// $BIKEOFC_WORKER / $BIKEOFC_COORDINATOR, then beside the running executable, then the
/// build tree, then the install prefix's bin. @throws std::runtime_error if none exists.
std::string service_binary_path(std::string_view name);

}  // namespace bikeofc::protocol
