#pragma once
// Names of this process as the services and the database record them.

#include <string>

namespace bikeofc::protocol {

std::string host_name();
/// "<host>:<pid>": the worker name stored with every trial, the client name in requests.
std::string process_name();
/// `digits` random hex digits from std::random_device (for ids that must not repeat
/// across restarts: worker ids, coordinator ids, request ids).
std::string random_hex(int digits);

}  // namespace bikeofc::protocol
