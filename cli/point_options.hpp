#pragma once
// The options shared by the subcommands that simulate one point (`model`, `trial`): the
// model, its MODEL.md section 6 conventions, the controller and the trial settings.

#include <array>
#include <optional>

#include <CLI/CLI.hpp>

#include "bikeofc/core/point_spec.hpp"

namespace bikeofc::cli {

struct PointOptions {
  core::PointSpec spec;
  double noise = 0.015;  // sets the three amplitudes
  core::RiderSubject subject = core::RiderSubject::A;  // [W]'s rider: sets every gain and delay
  // Explicit rider values (kh0..kh4, kb1..kb4, tau1..tau4 in that order) over the subject's.
  std::array<std::optional<double>, 13> rider_values;
};

/// Options of the model and controller (both commands).
void add_model_options(CLI::App& command, PointOptions& options);
/// The sensorimotor delays and their compensation (MODEL.md section 5; `trial`, `stability`).
void add_delay_options(CLI::App& command, PointOptions& options);
/// The controller and [W]'s PD rider (`--controller pd_delay`, `--subject`, `--kb1`, ...).
void add_rider_options(CLI::App& command, PointOptions& options);
/// Options of the closed-loop trial (`trial` only; includes add_delay_options).
void add_trial_options(CLI::App& command, PointOptions& options);

/// The spec the options describe, validated by the core's range checks.
/// @throws UsageError naming the option and its allowed range.
core::PointSpec resolve_point(const PointOptions& options);

}  // namespace bikeofc::cli
