#pragma once
// The options shared by the subcommands that simulate one point (`model`, `trial`): the
// model, its MODEL.md section 6 conventions, the controller and the trial settings.

#include <CLI/CLI.hpp>

#include "bikeofc/core/point_spec.hpp"

namespace bikeofc::cli {

struct PointOptions {
  core::PointSpec spec;
  double noise = 0.015;  // sets the three amplitudes
};

/// Options of the model and controller (both commands).
void add_model_options(CLI::App& command, PointOptions& options);
/// The sensorimotor delays and their compensation (MODEL.md section 5; `trial`, `stability`).
void add_delay_options(CLI::App& command, PointOptions& options);
/// Options of the closed-loop trial (`trial` only; includes add_delay_options).
void add_trial_options(CLI::App& command, PointOptions& options);

/// The spec the options describe, validated by the core's range checks.
/// @throws UsageError naming the option and its allowed range.
core::PointSpec resolve_point(const PointOptions& options);

}  // namespace bikeofc::cli
