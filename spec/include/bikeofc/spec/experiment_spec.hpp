#pragma once
// Experiment specs (schemas/experiment.schema.json): parsing, validation with JSON-pointer
// errors, and expansion into sweep points. Shared by the CLI, coordinator and worker.
//
// Point parameter names (the keys of "parameters", of "sweep" axes, and of point JSON):
//   model options:    speed, gravity, damping ("literal"|"critical"), damping_ratio,
//                     time_constant, hip_torque ("internal"|"upper_body"),
//                     slip_angle ("linear"|"exact")
//   controller:       controller ("ofc"|"pd_delay"), noise (sets the three below), noise_steer, noise_hip, noise_sensor,
//                     motor_fraction, sensor_fraction, speed_fraction, kalman
//                     ("predictor"|"current"), noise_model ("paper"|"white"), motor_delay,
//                     sensory_delay, delay_compensation ("naive"|"predictive"), cost_steer, cost_upper_body, effort_steer, effort_hip
//   PD rider [W]:     subject ("A".."E": [W]'s mean gains and delays; sets the thirteen that
//                     follow, which override it), kh0..kh4, kb1..kb4, tau1..tau4 (seconds)
//   trial:            max_curvature, max_steer_angle (added: the fall criterion |delta| >
//                     max_steer_angle of MODEL.md section 6 item 5)
// Top-level spec fields: name, model ("sdp"|"bdp"), trials, duration, dt, integrator
// ("dopri5"|"rk4"), substeps, rtol, atol, seed, parameters, sweep, combine ("grid"|"zip"),
// description, job_size (trials per job; default chosen by the coordinator), kind ("trials",
// the default, or "stability": one linear stability analysis per point, no trials).
//
// Sweep axes are combined in the order of the "sweep" object's keys as nlohmann::json holds
// them, i.e. sorted by name (nlohmann::json does not keep the order of the text, and the
// expansion must not depend on how the text was written: the hash would not tell). For an
// explicit order, "sweep" may also be an array of one-key objects,
// [{"noise": [...]}, {"speed_fraction": {...}}], first axis varying slowest in a grid.
// Values: a list, {"linspace": [a, b, n]} (a + i (b - a) / (n - 1)) or {"logspace": [a, b, n]}
// (geometric from the VALUE a to the value b, a, b > 0); both end exactly on a and b.
// "noise" sets noise_steer, noise_hip and noise_sensor; a noise_* given anywhere (parameters
// or sweep) overrides it. A name may be in "parameters" or be an axis, not both.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/core/point_spec.hpp"

namespace bikeofc::spec {

/// One rule broken at one place of the submitted document.
struct SpecError {
  std::string pointer;  // JSON pointer of the bad field, e.g. "/sweep/speed_fraction/linspace/2"
  std::string message;  // the value and the rule, e.g. "-1: must be in (0, 10]"
};

/// Thrown for a spec that breaks any rule (an invalid_argument, so the CLI exits 2);
/// what() lists every error, one per line,
/// as "<pointer>: <message>".
class SpecInvalid : public std::invalid_argument {
 public:
  explicit SpecInvalid(std::vector<SpecError> errors);
  const std::vector<SpecError>& errors() const { return errors_; }

 private:
  std::vector<SpecError> errors_;
};

struct SpecLimits {
  std::int64_t max_trials_total = 10'000'000;  // points x trials per experiment
  std::int64_t max_points = 1'000'000;
  std::int64_t max_intervals_per_trial = 10'000'000;  // duration / (2 dt)
};

struct SweepPoint {
  std::int64_t index = 0;  // 0-based, in expansion order
  nlohmann::json values;   // the swept values by axis name, e.g. {"speed_fraction": 0.9}
  core::PointSpec point;   // base parameters with this point's values applied
};

/// What an experiment computes at each point: closed-loop trials, or the linear stability
/// of its delayed closed loop (core::point_stability; "kind": "stability", one per point).
enum class ExperimentKind { trials, stability };

struct ExperimentSpec {
  std::string name;
  ExperimentKind kind = ExperimentKind::trials;
  nlohmann::json document;  // the spec as submitted (one experiment)
  std::string hash;         // hex hash of the canonical dump of `document`
  std::uint64_t seed = 0;
  std::int64_t trials_per_point = 0;
  std::int64_t job_size = 0;      // 0: let the coordinator choose
  std::vector<std::string> axes;  // swept parameter names, in expansion order (see top)
  std::vector<SweepPoint> points;  // use point_count() and point(i): expansion may become lazy
  std::int64_t point_count() const { return static_cast<std::int64_t>(points.size()); }
  /// The sweep point of index `index` in [0, point_count()).
  SweepPoint point(std::int64_t index) const { return points.at(static_cast<std::size_t>(index)); }
  std::int64_t trials_total() const { return trials_per_point * point_count(); }
};

/// Validates and expands one experiment. @throws SpecInvalid listing every error.
ExperimentSpec parse_experiment(const nlohmann::json& document, const SpecLimits& limits = {});

/// A spec file holds one experiment object, or {"experiments": [ ... ]}.
/// @throws SpecInvalid (pointers are relative to the file, e.g. "/experiments/1/trials"),
///         including for malformed JSON (pointer "" and the parser's message).
std::vector<ExperimentSpec> parse_spec_text(const std::string& text, const SpecLimits& limits = {});

/// The resolved settings of a point as the flat parameter object above plus the top-level
/// trial fields (model, duration, dt, integrator, substeps, rtol, atol): what a job carries
/// to a worker. point_from_json(point_to_json(p)) == p, bit for bit.
nlohmann::json point_to_json(const core::PointSpec& point);
/// @throws SpecInvalid for unknown fields, wrong types or values out of range.
core::PointSpec point_from_json(const nlohmann::json& json);

// ---- Additions (beyond the first contract) ----

/// The point parameter names listed at the top of this file, in that order (storage makes one
/// column of each).
const std::vector<std::string>& point_parameter_names();
/// The top-level fields of an experiment object listed at the top of this file.
const std::vector<std::string>& top_level_fields();

/// n values from a to b, a + i (b - a) / (n - 1); the last is b exactly; n = 1 gives {a}.
std::vector<double> linspace(double a, double b, std::int64_t n);
/// n values geometric from a to b (a, b > 0): a (b / a)^(i / (n - 1)); ends exactly on a, b.
std::vector<double> logspace(double a, double b, std::int64_t n);

/// FNV-1a 64-bit of `bytes` as 16 lowercase hex digits.
std::string fnv1a_hex(std::string_view bytes);
/// The spec hash: fnv1a_hex of document.dump() (sorted keys, round-trip number format).
std::string spec_hash(const nlohmann::json& document);

/// Maps the core's FieldErrors of one sweep point to the pointers of `experiment`'s document
/// (a swept field to its axis under /sweep, a parameter to /parameters/<field>, a top-level
/// trial field to /<field>). Used by parse_experiment when core::validate is available.
std::vector<SpecError> map_field_errors(const std::vector<core::FieldError>& errors,
                                        const nlohmann::json& document, const SweepPoint& point);

}  // namespace bikeofc::spec
