#pragma once
// Every enumerated option of a point, spelled once: to_string (core/src/enum_names.cpp) is a
// switch with no default for each enum, so -Wswitch names it when an enumerator is added, and
// the list of names and the parser are derived from it. The names are those of experiment
// specs, point JSON, the CLI and the result database.

#include <optional>
#include <string_view>
#include <vector>

#include "bikeofc/core/controller_spec.hpp"
#include "bikeofc/core/model_spec.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "bikeofc/core/trial_settings.hpp"

namespace bikeofc::core {

/// The names of every enumerator of `Enum`, in declaration order. Relies on the enumerators
/// being 0, 1, 2, ... (none of these enums sets a value) and on to_string returning nullptr
/// for a value that is no enumerator.
template <typename Enum>
std::vector<std::string_view> enum_names() {
  std::vector<std::string_view> names;
  for (int i = 0;; ++i) {
    const char* name = to_string(static_cast<Enum>(i));
    if (name == nullptr) return names;
    names.emplace_back(name);
  }
}

/// The enumerator named `name` (exactly, case-sensitive), or nullopt.
template <typename Enum>
std::optional<Enum> parse_enum(std::string_view name) {
  for (int i = 0;; ++i) {
    const char* candidate = to_string(static_cast<Enum>(i));
    if (candidate == nullptr) return std::nullopt;
    if (name == candidate) return static_cast<Enum>(i);
  }
}

}  // namespace bikeofc::core
