#pragma once
// The options of the subcommands that compute one point (`model`, `trial`, `stability`): one
// per parameter of core's registry (bikeofc/core/parameter_registry.hpp), "--speed-fraction"
// for speed_fraction, with the registry's help, range, choices (by name only) and default.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bikeofc/core/point_spec.hpp"

namespace bikeofc::cli {

/// What the command line gave, by core::parameters() index; unset: the registry's default.
struct PointOptions {
  std::vector<std::optional<double>> numbers;
  std::vector<std::optional<std::int64_t>> integers;
  std::vector<std::optional<std::string>> choices;
  PointOptions();
};

/// One option per registry parameter.
void add_point_options(CLI::App& command, PointOptions& options);

/// The point the options describe: PointSpec's defaults with the given values applied in
/// registry order (so --noise before --noise-steer, --subject before --kb1), validated by
/// the core's range checks. @throws UsageError naming the option and its allowed range.
core::PointSpec resolve_point(const PointOptions& options);

}  // namespace bikeofc::cli
