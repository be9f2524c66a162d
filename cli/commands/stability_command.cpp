// `bikeofc stability`: linear stability of one point's delayed closed loop, without
// simulation (MODEL.md section 5), or the rightmost root of a test delay equation.

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bikeofc/core/characteristic_roots.hpp"
#include "bikeofc/core/pd_rider_linearisation.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "point_options.hpp"
#include "record_output.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

struct StabilityOptions {
  PointOptions point;
  std::string format = "text";
  double dde_scalar_delay = -1.0;  // > 0: analyse x'(t) = -x(t - tau) instead of the point
};

void run_dde_test(const StabilityOptions& options) {
  core::DelayEquation equation;
  equation.A0 = Eigen::MatrixXd::Zero(1, 1);
  equation.terms.push_back({Eigen::MatrixXd::Constant(1, 1, -1.0), options.dde_scalar_delay});
  const core::CharacteristicRoots roots = core::rightmost_roots(equation);
  const std::complex<double> s = roots.roots.front();
  if (is_json_format(options.format)) {
    nlohmann::json out{{"equation", "x'(t) = -x(t - tau)"},
                       {"tau", options.dde_scalar_delay},
                       {"rightmost_root", {s.real(), std::abs(s.imag())}},
                       {"spectral_abscissa", roots.spectral_abscissa},
                       {"stable", roots.stable},
                       {"residual", roots.residual}};
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout.precision(10);
  std::cout << "x'(t) = -x(t - tau), tau = " << options.dde_scalar_delay << " s\n"
            << "rightmost roots " << s.real() << " +- " << std::abs(s.imag())
            << " i (relative residual " << roots.residual << ")\n"
            << "stable: " << bool_text(roots.stable) << "\n";
}

// [W]'s rider: the sampled loop that `bikeofc trial` simulates, and the continuous-time loop
// of [W] with the delays as given.
void run_pd_rider(const core::PointSpec& spec, bool json) {
  const core::DiscreteStability sampled = core::discrete_stability(spec);
  const core::CharacteristicRoots continuous = core::pd_rider_continuous_stability(spec);
  const std::complex<double> root = continuous.roots.front();
  // The delays the loop runs: tau3 and tau4 with the steering actuation delay added.
  const core::PdRiderDelays tau = spec.controller.pd_rider().delayed_rider().delays;
  const double actuation = spec.controller.pd_rider().steering_actuation_delay;
  const auto subject = core::matching_subject(spec.controller.pd_rider().rider);
  // The bikebot's loop is of neutral type: its difference operator's check (MODEL.md
  // sections 5 and 7).
  const core::DifferenceOperatorStability& difference = continuous.difference;
  const bool neutral = difference.check != core::DifferenceOperatorCheck::none;
  const char* check =
      difference.check == core::DifferenceOperatorCheck::companion ? "companion" : "norm_bound";
  const auto nullable = [](double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
  };
  if (json) {
    nlohmann::json out{{"model", core::to_string(spec.model.kind)},
                       {"controller", "pd_delay"},
                       {"subject", subject ? core::to_string(*subject) : "custom"},
                       {"speed", spec.model.speed},
                       {"delays", {tau.tau1, tau.tau2, tau.tau3, tau.tau4}},
                       {"control_interval", sampled.control_interval},
                       {"augmented_dimension", sampled.dimension},
                       {"spectral_radius", sampled.spectral_radius},
                       {"stable", sampled.stable},
                       {"rightmost_root", {root.real(), std::abs(root.imag())}},
                       {"spectral_abscissa", continuous.spectral_abscissa},
                       {"continuous_stable", continuous.stable},
                       {"residual", continuous.residual}};
    if (neutral) {
      out["difference_operator"] = {{"check", check},
                                    {"radius", difference.radius},
                                    {"abscissa", nullable(difference.abscissa)},
                                    {"stable", difference.stable}};
    }
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout.precision(8);
  std::cout << "model " << core::to_string(spec.model.kind) << ", [W] PD rider "
            << (subject ? core::to_string(*subject) : "(custom)") << ", v = " << spec.model.speed
            << " m/s, delays tau1..tau4 = " << tau.tau1 << ", " << tau.tau2 << ", " << tau.tau3
            << ", " << tau.tau4 << " s"
            << (actuation > 0.0 ? " (tau3, tau4 with the steering actuation delay " +
                                      format_number(actuation, "%g") + " s)"
                                : std::string())
            << "\n"
            << "sampled loop (h = " << sampled.control_interval
            << " s, delays rounded to intervals): " << sampled.dimension
            << " states, spectral radius " << sampled.spectral_radius
            << ", stable: " << bool_text(sampled.stable) << "\n"
            << "continuous loop: rightmost root " << root.real() << " +- " << std::abs(root.imag())
            << " i (relative residual " << continuous.residual
            << "), stable: " << bool_text(continuous.stable) << "\n";
  if (!neutral) return;
  std::cout << "  rightmost roots:";
  for (const std::complex<double>& s : continuous.roots) {
    if (s.imag() > 0.0) std::cout << " " << s.real() << " +- " << s.imag() << "i,";
    if (s.imag() == 0.0) std::cout << " " << s.real() << ",";  // (a pair's other half skipped)
  }
  std::cout << "\n  neutral: difference operator " << check << " radius " << difference.radius;
  if (difference.check == core::DifferenceOperatorCheck::companion)
    std::cout << ", c_D = " << difference.abscissa << " 1/s (base delay " << difference.base_delay
              << " s)";
  std::cout << ", stable: " << bool_text(difference.stable) << "\n";
}

void run(const StabilityOptions& options) {
  if (options.dde_scalar_delay > 0) return run_dde_test(options);
  const core::PointSpec spec = resolve_point(options.point);
  if (spec.controller.kind() == core::ControllerKind::pd_delay)
    return run_pd_rider(spec, is_json_format(options.format));
  const core::DiscreteStability result = core::discrete_stability(spec);
  const double h = result.control_interval;
  // docs/DELAYS.md section 2: the balanced dense eigensolver loses the predictive loop's
  // radius beyond about 150 intervals of total delay (2e-4 off at 150, above 1 at ~190).
  const int total_intervals = result.motor_intervals + result.sensory_intervals;
  const bool reliable =
      spec.controller.ofc().delay_compensation == core::DelayCompensation::naive ||
      total_intervals <= 150;
  if (is_json_format(options.format)) {
    nlohmann::json out{
        {"model", core::to_string(spec.model.kind)},
        {"compensation", core::to_string(spec.controller.ofc().delay_compensation)},
        {"kalman_form", core::to_string(spec.controller.ofc().kalman_form)},
        {"speed_fraction", spec.controller.speed_fraction},
        {"control_interval", h},
        {"motor_delay", spec.controller.ofc().motor_delay},
        {"sensory_delay", spec.controller.ofc().sensory_delay},
        {"motor_delay_intervals", result.motor_intervals},
        {"sensory_delay_intervals", result.sensory_intervals},
        {"motor_delay_simulated", result.motor_intervals * h},
        {"sensory_delay_simulated", result.sensory_intervals * h},
        {"augmented_dimension", result.dimension},
        {"spectral_radius", result.spectral_radius},
        {"stable", result.stable},
        {"reliable", reliable},
    };
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout.precision(8);
  std::cout << "model " << core::to_string(spec.model.kind) << ", "
            << core::to_string(spec.controller.ofc().delay_compensation) << " OFC, h = " << h
            << " s\n"
            << "motor delay " << spec.controller.ofc().motor_delay << " s -> "
            << result.motor_intervals << " intervals (" << result.motor_intervals * h
            << " s); sensory delay " << spec.controller.ofc().sensory_delay << " s -> "
            << result.sensory_intervals << " intervals (" << result.sensory_intervals * h << " s)\n"
            << "augmented discrete loop: " << result.dimension << " states, spectral radius "
            << result.spectral_radius << "\n"
            << "stable: " << bool_text(result.stable) << "\n";
  if (!reliable) {
    std::cout
        << "warning: total delay " << total_intervals
        << " intervals > 150: the dense eigensolver is not accurate for predictive loops this long "
           "(docs/DELAYS.md section 2); with speed_fraction = 1 the exact radius is "
           "max(rho(A_h - B_h M), rho(A_h - L))\n";
  }
}

}  // namespace

void register_stability_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "stability",
      "Linear stability of the delayed closed loop at one point (spectral radius, no simulation)");
  auto options = std::make_shared<StabilityOptions>();
  add_point_options(*command, options->point);
  command
      ->add_option(
          "--dde-scalar", options->dde_scalar_delay,
          "Test mode: rightmost characteristic root of x'(t) = -x(t - TAU) (stable iff TAU < pi/2)")
      ->check(CLI::PositiveNumber);
  add_format_option(*command, options->format, {"text"}, "one object");
  command->callback([options] { run(*options); });
}

}  // namespace bikeofc::cli
