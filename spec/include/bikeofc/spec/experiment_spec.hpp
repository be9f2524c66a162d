#pragma once
// Experiment specs (schemas/experiment.schema.json): parsing, validation with JSON-pointer
// errors, and expansion into sweep points (lazily: ExperimentSpec::point computes point i
// from the axes, so that a 1e6-point sweep costs no memory per point). Shared by the CLI,
// coordinator and worker. Input is read strictly (parse_json_text): duplicate keys,
// overflowing numbers, NaN and Infinity are refused at their pointer; bounded by SpecLimits.
//
// The point parameters (the keys of "parameters", of "sweep" axes, and of point JSON) and the
// top-level trial fields (model, duration, dt, integrator, substeps, rtol, atol) are core's
// parameter registry (bikeofc/core/parameter_registry.hpp): names, types, ranges and choices.
// "noise" sets noise_steer, noise_hip and noise_sensor; "subject" ("A".."E": [W]'s mean gains
// and delays) sets kh0..kh4, kb1..kb4 and tau1..tau4; either is overridden by what it sets.
// Top-level spec fields: name, the registry's top-level fields, trials, seed, parameters,
// sweep, combine ("grid"|"zip"), description, job_size (trials per job; default chosen by the
// coordinator), kind ("trials", the default, or another kind's name; each kind's own fields,
// such as a threshold experiment's "threshold" object, are read by the kind: docs/KINDS.md,
// kinds/<kind>/spec/).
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
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/core/point_spec.hpp"
#include "bikeofc/spec/computation.hpp"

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

/// The bounds on what one submission may ask for, each refused as a SpecInvalid whose message
/// names the limit as "<name> = <value>" (so the CLI exits 2 naming it). All are plain
/// members, so that a coordinator can expose each as an option.
///
///   limit                       default     bounds
///   max_spec_bytes              4 MiB       bytes of one submitted text (parse_spec_text and
///                                           parse_json_text refuse it before parsing). The
///                                           shipped specs are at most 17 KB; a DOM of nlohmann
///                                           JSON takes up to ~16 bytes per byte of text, so a
///                                           4 MiB text costs at most ~64 MB while it is read,
///                                           and lists of some 400,000 explicit values still
///                                           fit (a linspace or logspace gives any count).
///   max_nesting_depth           32          levels of nested arrays and objects (a spec needs
///                                           7: experiments/sweep/axis/linspace).
///                                           nlohmann::json's copy, comparison and dump
///                                           recurse, so depth must be bounded for them not to
///                                           exhaust the stack.
///   max_experiments             1000        experiments in one file ({"experiments": [...]}).
///   max_points                  1,000,000   sweep points of one experiment (and values of an
///                                           axis).
///   max_results_per_experiment  10,000,000  results of one experiment (results_total():
///                                           points x trials, or points analysed; about 4.4 GB
///                                           of database per 10 million trial rows).
///   max_results_per_submission  10,000,000  the sum of results_total() over all experiments
///                                           of one file: a file of many experiments may not
///                                           ask for more than one large experiment.
///   max_intervals_per_trial     10,000,000  control intervals of one trial, duration / (2 dt).
///   max_planning_bytes          1 GiB       the coordinator's memory for planning one
///                                           threshold or boundary experiment's rounds, as
///                                           spec/planning_cost.hpp estimates it from the spec
///                                           (the shipped service has MemoryMax=2G).
///   max_planning_evaluations    2e10        grid evaluations of one round's planning
///                                           (planning_cost.hpp; about 10 s of one core).
struct SpecLimits {
  std::int64_t max_spec_bytes = 4 * 1024 * 1024;
  std::int64_t max_nesting_depth = 32;
  std::int64_t max_experiments = 1000;
  std::int64_t max_points = 1'000'000;
  std::int64_t max_results_per_experiment = 10'000'000;  // results_total() of one experiment
  std::int64_t max_results_per_submission = 10'000'000;
  std::int64_t max_intervals_per_trial = 10'000'000;  // duration / (2 dt)
  std::int64_t max_planning_bytes = std::int64_t{1} << 30;
  std::int64_t max_planning_evaluations = 20'000'000'000;
};

struct SweepPoint {
  std::int64_t index = 0;  // 0-based, in expansion order
  nlohmann::json values;   // the swept values by axis name, e.g. {"speed_fraction": 0.9}
  core::PointSpec point;   // base parameters with this point's values applied
};

/// How ExperimentSpec::point computes its points (spec/src/sweep_expansion.hpp).
struct SweepExpansion;

struct ExperimentSpec {
  std::string name;
  Computation computation = TrialsComputation{};  // "kind" and "trials"
  nlohmann::json document;                        // the spec as submitted (one experiment)
  std::string hash;                               // hex hash of the canonical dump of `document`
  std::uint64_t seed = 0;
  std::int64_t job_size = 0;      // 0: let the coordinator choose
  std::vector<std::string> axes;  // swept parameter names, in expansion order (see top)
  // The axes and the base point, shared (immutable) by the copies of this spec: the points
  // are computed on demand by point(i), never stored, so that memory does not grow with the
  // number of points. Null in a default-constructed spec, which has no points.
  std::shared_ptr<const SweepExpansion> expansion;

  std::int64_t point_count() const;
  /// The sweep point of index `index` in [0, point_count()), computed from the axes (the
  /// same values bit for bit whenever it is asked). @throws std::out_of_range otherwise.
  SweepPoint point(std::int64_t index) const;
  /// The results the experiment stores (at most, for a threshold experiment): points x trials,
  /// one analysis per point, or each threshold's trial budget.
  std::int64_t results_total() const { return spec::results_total(computation, point_count()); }
};

/// Validates and expands one experiment. @throws SpecInvalid listing every error.
ExperimentSpec parse_experiment(const nlohmann::json& document, const SpecLimits& limits = {});

/// A spec file holds one experiment object, or {"experiments": [ ... ]}.
/// @throws SpecInvalid (pointers are relative to the file, e.g. "/experiments/1/trials"),
///         including for malformed JSON (pointer "" and the parser's message).
///         A text over limits.max_spec_bytes is refused before it is parsed.
std::vector<ExperimentSpec> parse_spec_text(const std::string& text, const SpecLimits& limits = {});

/// Reads JSON text as the spec layer accepts it (used by parse_spec_text; also for point
/// JSON): at most limits.max_spec_bytes and limits.max_nesting_depth, no duplicate keys
/// ("/parameters/noise: duplicate key ..."), every number finite (1e400, NaN and Infinity are
/// refused at the field's pointer with its allowed values), well-formed UTF-8.
/// @throws SpecInvalid listing every error found.
nlohmann::json parse_json_text(std::string_view text, const SpecLimits& limits = {});

/// The resolved settings of a point as a flat object of every registry entry but the
/// shorthands (noise, subject), plus the constants no parameter sets, under "constants" when
/// they differ from the defaults: what a job carries to a worker.
/// point_from_json(point_to_json(p)) == p, bit for bit, for any p that validate() accepts.
nlohmann::json point_to_json(const core::PointSpec& point);
/// @throws SpecInvalid for unknown fields, wrong types or values out of range.
core::PointSpec point_from_json(const nlohmann::json& json);

/// The point parameter names (the registry's sweepable entries), in the registry's order
/// (storage makes one column of each).
const std::vector<std::string>& point_parameter_names();
/// The top-level fields of an experiment object listed at the top of this file.
const std::vector<std::string>& top_level_fields();

/// n values from a to b, a + i (b - a) / (n - 1); the last is b exactly; n = 1 gives {a}.
std::vector<double> linspace(double a, double b, std::int64_t n);
/// n values geometric from a to b (a, b > 0): a (b / a)^(i / (n - 1)); ends exactly on a, b.
std::vector<double> logspace(double a, double b, std::int64_t n);
/// linspace(a, b, n)[i] and logspace(a, b, n)[i], computed alone (bit for bit the same).
double linspace_value(double a, double b, std::int64_t n, std::int64_t i);
double logspace_value(double a, double b, std::int64_t n, std::int64_t i);

/// FNV-1a 64-bit of `bytes` as 16 lowercase hex digits.
std::string fnv1a_hex(std::string_view bytes);
/// The spec hash: fnv1a_hex of document.dump() (sorted keys, round-trip number format).
std::string spec_hash(const nlohmann::json& document);

/// Maps the core's FieldErrors of one sweep point to the pointers of `experiment`'s document
/// (a swept field to its axis under /sweep, a parameter to /parameters/<field>, a top-level
/// trial field to /<field>). Used by parse_experiment.
std::vector<SpecError> map_field_errors(const std::vector<core::FieldError>& errors,
                                        const nlohmann::json& document, const SweepPoint& point);

}  // namespace bikeofc::spec
