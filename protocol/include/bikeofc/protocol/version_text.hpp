#pragma once
// What `--version` prints, the same in every program of bikeofc (bikeofc, bikeofc-coordinator,
// bikeofc-worker): the program and release, the core version (its source hash: the one a
// stored result records), the build flags and the DDS protocol version (a coordinator and its
// workers must agree on it).

#include <string>

#include "bikeofc/core/build_info.hpp"
#include "bikeofc/protocol/messages.hpp"

namespace bikeofc::protocol {

inline std::string version_text(const std::string& program) {
  return program + " " + core::core_semantic_version() + "\ncore " + core::core_version() +
         "\nbuild flags " + core::build_flags() + "\nDDS protocol " +
         std::to_string(protocol_version);
}

}  // namespace bikeofc::protocol
