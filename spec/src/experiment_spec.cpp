// Parsing, validation and expansion of experiment specs (experiment_spec.hpp).
// Validation walks the whole document and collects every error before throwing, so that a
// user fixes a spec in one round.

#include "bikeofc/spec/experiment_spec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>

#include "bikeofc/core/check.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/spec/planning_cost.hpp"
#include "boundary_spec.hpp"
#include "parameters.hpp"
#include "sweep_expansion.hpp"
#include "text_rules.hpp"
#include "threshold_spec.hpp"

namespace bikeofc::spec {
namespace {

using detail::Axis;
using detail::AxisGenerator;
using detail::Parameter;
using detail::ParameterType;
using detail::pointer_child;
using detail::Range;
using detail::show;
using nlohmann::json;

constexpr std::int64_t kMaxTrialsPerPoint = 100'000;
constexpr std::int64_t kMaxJobSize = 100'000;
constexpr std::size_t kMaxNameLength = 200;  // characters (code points), not bytes
constexpr std::size_t kMaxDescriptionLength = 10'000;
constexpr std::size_t kMaxCoreErrors = 50;

// The top-level fields of an experiment: its own, then the registry's fields that are the
// same for all its points (model, duration, dt, integrator, substeps, rtol, atol).
const std::vector<std::string_view> kTopLevelFields = [] {
  std::vector<std::string_view> fields = {"name",  "trials",    "seed",        "parameters",
                                          "sweep", "combine",   "description", "job_size",
                                          "kind",  "threshold", "boundary",    "store"};
  for (const Parameter& parameter : core::parameters()) {
    if (!parameter.sweepable) fields.push_back(parameter.name);
  }
  return fields;
}();

const Parameter& registry_entry(std::string_view name) {
  const Parameter* parameter = core::find_parameter(name);
  BIKEOFC_CHECK(parameter != nullptr, "no parameter " + std::string(name) + " in the registry");
  return *parameter;
}

/// `text` with its control characters (C0 and DEL) written as JSON escapes (\u0000): a key
/// or value quoted in a message may hold any of them, and what() is read up to the first
/// NUL, over DDS and on a terminal alike.
std::string escaped_controls(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    if (code >= 0x20 && code != 0x7f) {
      out += c;
      continue;
    }
    char escape[8];
    std::snprintf(escape, sizeof escape, "\\u%04x", code);
    out += escape;
  }
  return out;
}

std::string joined_errors(const std::vector<SpecError>& errors) {
  std::string text;
  for (const auto& error : errors) {
    if (!text.empty()) text += '\n';
    text += escaped_controls(error.pointer.empty() ? std::string("(document)") : error.pointer) +
            ": " + escaped_controls(error.message);
  }
  return text.empty() ? std::string("invalid experiment spec") : text;
}

class Errors {
 public:
  void add(std::string pointer, std::string message) {
    errors_.push_back({std::move(pointer), std::move(message)});
  }
  std::size_t size() const { return errors_.size(); }
  std::vector<SpecError>& list() { return errors_; }

 private:
  std::vector<SpecError> errors_;
};

void report_unknown(const std::string& pointer, std::string_view key, std::string_view what,
                    const std::vector<std::string_view>& allowed, Errors& errors) {
  std::string message = "unknown " + std::string(what) + " \"" + std::string(key) + "\"";
  if (auto hint = detail::closest_name(key, allowed)) {
    message += "; did you mean \"" + *hint + "\"?";
  } else {
    message += "; allowed: " + detail::quoted_list(allowed);
  }
  errors.add(pointer, message);
}

/// "$schema": the JSON Schema an editor validates the file against
/// (schemas/experiment.schema.json). Accepted where a document starts (an experiment, a file of
/// experiments) and ignored: not part of the stored spec or its hash.
constexpr std::string_view kSchemaKey = "$schema";

void check_schema_reference(const json& value, const std::string& pointer, Errors& errors) {
  if (!value.is_string())
    errors.add(pointer, "$schema = " + show(value) +
                            ": must be a string, the URI or path of the JSON Schema (it is "
                            "ignored, e.g. \"schemas/experiment.schema.json\")");
}

/// An integer in [low, high]; a float with an integral value counts (as in JSON Schema).
/// `limit`: the SpecLimits member that sets `high`, named when the value is over it.
std::optional<std::int64_t> read_integer(const json& value, const std::string& pointer,
                                         std::string_view name, std::int64_t low, std::int64_t high,
                                         Errors& errors, std::string_view limit = {}) {
  const std::string range = "[" + std::to_string(low) + ", " + std::to_string(high) + "]";
  std::optional<std::int64_t> result;
  bool out_of_range = false;
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      out_of_range = true;
    } else {
      result = static_cast<std::int64_t>(v);
    }
  } else if (value.is_number_integer()) {
    result = value.get<std::int64_t>();
  } else if (value.is_number_float()) {
    const double v = value.get<double>();
    if (std::isfinite(v) && v == std::floor(v)) {
      if (std::fabs(v) >= 9.2e18) {
        out_of_range = true;
      } else {
        result = static_cast<std::int64_t>(v);
      }
    }
  }
  if (!result && !out_of_range) {
    errors.add(pointer, std::string(name) + " = " + show(value) + ": must be an integer in " +
                            range + " (got " + detail::type_name(value) + ")");
    return std::nullopt;
  }
  if (out_of_range || *result < low || *result > high) {
    const bool over_limit =
        !limit.empty() && (out_of_range ? value.get<double>() > 0 : *result > high);
    errors.add(pointer, std::string(name) + " = " + show(value) + ": must be in " + range +
                            (over_limit ? " (more than the limit " + std::string(limit) + " = " +
                                              std::to_string(high) + ")"
                                        : ""));
    return std::nullopt;
  }
  return result;
}

std::optional<double> read_number(const json& value, const std::string& pointer,
                                  std::string_view name, const Range& range, Errors& errors) {
  if (!value.is_number()) {
    errors.add(pointer, std::string(name) + " = " + show(value) + ": must be a number " +
                            range.describe() + " (got " + detail::type_name(value) + ")");
    return std::nullopt;
  }
  const double v = value.get<double>();
  if (!range.contains(v)) {
    errors.add(
        pointer,
        std::string(name) + " = " + show(value) + ": must be " +
            (range.describe().front() == '[' || range.describe().front() == '(' ? "in " : "") +
            range.describe());
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> read_choice(const json& value, const std::string& pointer,
                                       std::string_view name,
                                       const std::vector<std::string_view>& choices,
                                       Errors& errors) {
  if (!value.is_string() ||
      std::find(choices.begin(), choices.end(), value.get<std::string>()) == choices.end()) {
    errors.add(pointer, std::string(name) + " = " + show(value) + ": must be one of " +
                            detail::quoted_list(choices));
    return std::nullopt;
  }
  return value.get<std::string>();
}

/// Checks a free-text field: a string of well-formed UTF-8, at most `max_length` characters
/// (code points, not bytes), without control characters (tab and newlines allowed with
/// `allow_layout`, for a description); a name must not be empty.
bool check_text(const json& value, const std::string& pointer, std::string_view name,
                std::size_t max_length, bool allow_layout, Errors& errors) {
  const std::string rule = std::string(allow_layout ? "a string" : "a non-empty string") +
                           " of at most " + std::to_string(max_length) +
                           " characters, without control characters" +
                           (allow_layout ? " other than tab and newlines" : "");
  const std::string field(name);
  if (!value.is_string()) {
    errors.add(pointer, field + " = " + show(value) + ": must be " + rule + " (got " +
                            detail::type_name(value) + ")");
    return false;
  }
  const std::string& text = value.get_ref<const std::string&>();
  const auto length = detail::utf8_length(text);
  if (!length) {
    errors.add(pointer, field + ": is not well-formed UTF-8; must be " + rule);
    return false;
  }
  if ((!allow_layout && *length == 0) || *length > max_length) {
    errors.add(pointer, field + " has " + std::to_string(*length) + " characters: must be " + rule);
    return false;
  }
  if (const auto control = detail::first_control_character(text, allow_layout)) {
    errors.add(pointer, field + " = " + show(value) + ": contains the control character " +
                            *control + "; must be " + rule);
    return false;
  }
  return true;
}

/// Checks one value of a parameter (a top-level field, a parameters entry or one value of an
/// axis) by its registry entry.
bool check_parameter_value(const Parameter& parameter, const json& value,
                           const std::string& pointer, Errors& errors) {
  switch (parameter.type) {
    case ParameterType::choice:
      return read_choice(value, pointer, parameter.name, parameter.choices, errors).has_value();
    case ParameterType::integer:
      return read_integer(value, pointer, parameter.name,
                          static_cast<std::int64_t>(parameter.range.low),
                          static_cast<std::int64_t>(parameter.range.high), errors)
          .has_value();
    case ParameterType::number:
      return read_number(value, pointer, parameter.name, parameter.range, errors).has_value();
  }
  return false;
}

/// Applies a value that check_parameter_value accepted.
void apply_parameter_value(const Parameter& parameter, const json& value, core::PointSpec& point) {
  if (parameter.is_numeric()) {
    parameter.set_number(point, value.get<double>());
  } else {
    parameter.set_choice(point, value.get_ref<const std::string&>());
  }
}

/// The controller's law decides which parameters a point has (core::Parameter::controller_only):
/// a parameter of one controller, given in parameters or as an axis, is refused when some point
/// of the experiment has the other controller. Checked once for the experiment, before any
/// point is resolved.
template <typename At>
void check_controller_parameters(const core::PointSpec& base, const std::vector<Parameter>& table,
                                 const std::vector<const json*>& base_values,
                                 const std::vector<Axis>& axes, const At& at, Errors& errors) {
  const Parameter& controller = registry_entry("controller");
  // The controllers of the experiment's points, and where they come from.
  std::set<std::string> controllers{std::string(controller.get_choice(base))};
  std::string source = "the experiment's controller is";
  if (const json* value = base_values[detail::parameter_index(&controller)]) {
    controllers = {value->get<std::string>()};
  }
  for (const Axis& axis : axes) {
    if (axis.parameter != &controller) continue;
    controllers.clear();
    for (std::int64_t i = 0; i < axis.size(); ++i)
      controllers.insert(axis.value(i).get<std::string>());
    source = "the sweep axis controller has";
  }
  auto check = [&](const Parameter& parameter, const std::string& pointer) {
    if (!parameter.controller_only) return;
    const std::string own = core::to_string(*parameter.controller_only);
    for (const std::string& other : controllers) {
      if (other == own) continue;
      errors.add(pointer, parameter.not_applicable_message(other, source));
      return;
    }
  };
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (base_values[i] != nullptr) check(table[i], pointer_child(at("parameters"), table[i].name));
  }
  for (const Axis& axis : axes) check(*axis.parameter, axis.pointer);
}

std::optional<Axis> parse_axis(const Parameter& parameter, const json& spec,
                               const std::string& pointer, const SpecLimits& limits,
                               Errors& errors) {
  Axis axis;
  axis.parameter = &parameter;
  axis.pointer = pointer;
  const std::string name(parameter.name);
  if (spec.is_array()) {
    if (spec.empty()) {
      errors.add(pointer, "axis " + name + ": must list at least one value");
      return std::nullopt;
    }
    if (static_cast<std::int64_t>(spec.size()) > limits.max_points) {
      errors.add(pointer, "axis " + name + " has " + std::to_string(spec.size()) +
                              " values: more than the limit max_points = " +
                              std::to_string(limits.max_points));
      return std::nullopt;
    }
    bool ok = true;
    for (std::size_t i = 0; i < spec.size(); ++i) {
      ok = check_parameter_value(parameter, spec[i], pointer_child(pointer, i), errors) && ok;
    }
    if (!ok) return std::nullopt;
    axis.values.assign(spec.begin(), spec.end());
    return axis;
  }
  const std::string shape =
      "must be a list of values, {\"linspace\": [a, b, n]} or {\"logspace\": [a, b, n]}";
  if (!spec.is_object() || spec.size() != 1 ||
      (!spec.contains("linspace") && !spec.contains("logspace"))) {
    if (spec.is_object() && spec.size() == 1) {
      report_unknown(pointer_child(pointer, spec.begin().key()), spec.begin().key(),
                     "axis generator", {"linspace", "logspace"}, errors);
    } else {
      errors.add(pointer, "axis " + name + " = " + show(spec) + ": " + shape);
    }
    return std::nullopt;
  }
  const std::string generator = spec.begin().key();
  const std::string generator_pointer = pointer_child(pointer, generator);
  const json& arguments = spec.begin().value();
  if (!parameter.is_numeric()) {
    errors.add(generator_pointer, "axis " + name + ": " + generator +
                                      " needs a numeric parameter; list the values of " + name +
                                      " (" + detail::quoted_list(parameter.choices) + ")");
    return std::nullopt;
  }
  if (!arguments.is_array() || arguments.size() != 3) {
    errors.add(generator_pointer, generator + " = " + show(arguments) +
                                      ": must be [a, b, n] (first value, last "
                                      "value, number of values)");
    return std::nullopt;
  }
  bool ok = true;
  std::array<double, 2> ends{};
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string end_pointer = pointer_child(generator_pointer, i);
    if (!check_parameter_value(parameter, arguments[i], end_pointer, errors)) {
      ok = false;
      continue;
    }
    ends[i] = arguments[i].get<double>();
    if (generator == "logspace" && !(ends[i] > 0.0)) {
      errors.add(end_pointer, name + " = " + show(arguments[i]) +
                                  ": a logspace runs geometrically between its values, which "
                                  "must be > 0");
      ok = false;
    }
  }
  const auto count =
      read_integer(arguments[2], pointer_child(generator_pointer, std::size_t{2}),
                   generator + " count n", 1, limits.max_points, errors, "max_points");
  if (!ok || !count) return std::nullopt;
  axis.generator = generator == "linspace" ? AxisGenerator::linspace : AxisGenerator::logspace;
  axis.first = ends[0];
  axis.last = ends[1];
  axis.count = *count;
  // Monotone between in-range ends, so this only guards against rounding at the ends (and
  // against a value that is not finite); one value at a time, none kept.
  for (std::int64_t i = 0; i < axis.count; ++i) {
    const double v = axis.value(i).get<double>();
    if (!parameter.range.contains(v)) {
      errors.add(generator_pointer,
                 name + " = " + show(json(v)) + ": must be in " + parameter.range.describe());
      return std::nullopt;
    }
  }
  return axis;
}

/// a * b, saturated at the int64 maximum.
std::int64_t saturating_product(std::int64_t a, std::int64_t b) {
  if (a != 0 && b > std::numeric_limits<std::int64_t>::max() / a) {
    return std::numeric_limits<std::int64_t>::max();
  }
  return a * b;
}

std::optional<ExperimentSpec> parse_one(const json& document, const std::string& prefix,
                                        const SpecLimits& limits, Errors& errors,
                                        bool check_points = true) {
  const std::size_t errors_before = errors.size();
  if (!document.is_object()) {
    errors.add(prefix,
               "an experiment must be a JSON object (got " + detail::type_name(document) + ")");
    return std::nullopt;
  }
  auto at = [&](std::string_view key) { return pointer_child(prefix, key); };
  for (const auto& [key, value] : document.items()) {
    if (key == kSchemaKey) {
      check_schema_reference(value, at(key), errors);
    } else if (std::find(kTopLevelFields.begin(), kTopLevelFields.end(), key) ==
               kTopLevelFields.end()) {
      report_unknown(at(key), key, "field", kTopLevelFields, errors);
    }
  }
  auto require = [&](std::string_view key) -> const json* {
    if (!document.contains(key)) {
      errors.add(at(key), "required field \"" + std::string(key) + "\" is missing");
      return nullptr;
    }
    return &document.at(std::string(key));
  };
  auto optional_field = [&](std::string_view key) -> const json* {
    auto it = document.find(key);
    return it == document.end() ? nullptr : &*it;
  };

  ExperimentSpec spec;
  core::PointSpec base;
  if (const json* name = require("name")) {
    if (check_text(*name, at("name"), "name", kMaxNameLength, false, errors)) {
      spec.name = name->get<std::string>();
    }
  }
  // The registry's top-level fields (model, duration, dt, integrator, substeps, rtol, atol).
  std::set<std::string_view> bad_fields;
  for (const Parameter& parameter : core::parameters()) {
    if (parameter.sweepable) continue;
    const json* value =
        parameter.name == "model" ? require("model") : optional_field(parameter.name);
    if (value == nullptr) continue;
    if (check_parameter_value(parameter, *value, at(parameter.name), errors)) {
      apply_parameter_value(parameter, *value, base);
    } else {
      bad_fields.insert(parameter.name);
    }
  }
  if (!bad_fields.contains("duration") && !bad_fields.contains("dt")) {
    const double duration = base.trial.duration;
    const double dt = base.trial.dt;
    const double intervals = duration / (2.0 * dt);
    if (intervals < 1.0) {
      errors.add(at("duration"), "duration = " + show(json(duration)) +
                                     ": must be at least one control interval (2 dt = " +
                                     show(json(2.0 * dt)) + ")");
    } else if (intervals > static_cast<double>(limits.max_intervals_per_trial)) {
      errors.add(
          at("dt"),
          "duration / (2 dt) = " + show(json(std::floor(intervals))) +
              " control intervals per trial: more than the limit "
              "max_intervals_per_trial = " +
              std::to_string(limits.max_intervals_per_trial) + "; dt must be >= " +
              show(json(duration / (2.0 * static_cast<double>(limits.max_intervals_per_trial)))) +
              " for duration = " + show(json(duration)));
    }
  }
  // "kind": "stability" analyses each point's linearised delayed loop instead of simulating
  // it (MODEL.md section 5): one analysis per point and no trials, so "trials" is left out
  // (a 1 is accepted, as the schema allows, and means nothing more).
  bool stability = false;
  bool threshold_kind = false;
  bool boundary_kind = false;
  if (const json* kind = optional_field("kind")) {
    if (auto choice = read_choice(*kind, at("kind"), "kind", kind_names(), errors)) {
      stability = *choice == kind_name(StabilityComputation{});
      threshold_kind = *choice == kind_name(ThresholdComputation{});
      boundary_kind = *choice == kind_name(BoundaryComputation{});
    }
  }
  std::optional<std::int64_t> trials;  // per point; absent for a stability experiment
  if (stability) {
    if (const json* value = optional_field("trials");
        value && !(value->is_number_integer() && *value == 1)) {
      errors.add(
          at("trials"),
          "trials = " + show(*value) +
              ": a stability experiment has one analysis per point (leave \"trials\" out, or 1)");
    }
  } else if (threshold_kind) {
    if (const json* value = optional_field("trials")) {
      errors.add(at("trials"), "trials = " + show(*value) +
                                   ": a threshold experiment places its own trials (leave "
                                   "\"trials\" out; threshold.trial_budget bounds them)");
    }
  } else if (boundary_kind) {
    if (const json* value = optional_field("trials")) {
      errors.add(at("trials"), "trials = " + show(*value) +
                                   ": a boundary experiment analyses points, it runs no trials "
                                   "(leave \"trials\" out)");
    }
  } else if (const json* value = require("trials")) {
    trials = read_integer(*value, at("trials"), "trials", 1, kMaxTrialsPerPoint, errors);
  }
  // "kind": "threshold" estimates thresholds adaptively (docs/ADAPTIVE.md); its "threshold"
  // object names the stimulus, which becomes the sweep's last axis.
  std::optional<ThresholdComputation> threshold;
  if (threshold_kind) {
    if (const json* value = require("threshold")) {
      threshold = detail::parse_threshold(*value, at("threshold"), errors.list());
    }
  } else if (optional_field("threshold") != nullptr && optional_field("kind") != nullptr) {
    errors.add(at("threshold"), "threshold: only a \"kind\": \"threshold\" experiment has one");
  } else if (optional_field("threshold") != nullptr) {
    errors.add(at("threshold"),
               "threshold: only a \"kind\": \"threshold\" experiment has one (add \"kind\": "
               "\"threshold\")");
  }
  // "kind": "boundary" traces a stable region's boundary (docs/ADAPTIVE.md); its "boundary"
  // object names the plane's two parameters, which become the sweep's last two axes.
  std::optional<BoundaryComputation> boundary;
  if (boundary_kind) {
    if (const json* value = require("boundary")) {
      boundary = detail::parse_boundary(*value, at("boundary"), errors.list());
    }
  } else if (optional_field("boundary") != nullptr) {
    errors.add(at("boundary"),
               "boundary: only a \"kind\": \"boundary\" experiment has one (add \"kind\": "
               "\"boundary\")");
  }
  // "store": "summary" keeps per point each block of 64 trials as sufficient statistics
  // (core/trial_summary.hpp) instead of a row per trial: for trials experiments only (a
  // threshold's rounds are planned from its trials' rows, the others store analyses).
  TrialStore store = TrialStore::trials;
  if (const json* value = optional_field("store")) {
    if (auto choice = read_choice(*value, at("store"), "store", store_names(), errors)) {
      store = *choice == store_name(TrialStore::summary) ? TrialStore::summary : TrialStore::trials;
      if (store == TrialStore::summary && (stability || threshold_kind || boundary_kind)) {
        errors.add(at("store"),
                   "store = \"summary\": only a trials experiment (\"kind\": "
                   "\"trials\") stores summaries; allowed here: \"trials\"");
      }
    }
  }
  spec.seed = 1;
  if (const json* value = optional_field("seed")) {
    if (auto v = read_integer(*value, at("seed"), "seed", 0,
                              std::numeric_limits<std::int64_t>::max(), errors)) {
      spec.seed = static_cast<std::uint64_t>(*v);
    }
  }
  if (const json* value = optional_field("job_size")) {
    if (auto v = read_integer(*value, at("job_size"), "job_size", 1, kMaxJobSize, errors)) {
      spec.job_size = *v;
    }
  }
  if (const json* value = optional_field("description")) {
    check_text(*value, at("description"), "description", kMaxDescriptionLength, true, errors);
  }
  std::string combine = "grid";
  if (const json* value = optional_field("combine")) {
    combine =
        read_choice(*value, at("combine"), "combine", {"grid", "zip"}, errors).value_or("grid");
  }

  // Base parameters.
  const auto& table = core::parameters();
  const auto& names = detail::point_parameter_names_view();
  std::vector<const json*> base_values(table.size(), nullptr);
  const json* parameters = optional_field("parameters");
  if (parameters != nullptr) {
    if (!parameters->is_object()) {
      errors.add(at("parameters"),
                 "parameters = " + show(*parameters) + ": must be an object of parameter values");
    } else {
      for (const auto& [key, value] : parameters->items()) {
        const std::string pointer = pointer_child(at("parameters"), key);
        const Parameter* parameter = detail::find_point_parameter(key);
        if (parameter == nullptr) {
          report_unknown(pointer, key, "parameter", names, errors);
        } else if (check_parameter_value(*parameter, value, pointer, errors)) {
          base_values[detail::parameter_index(parameter)] = &value;
        }
      }
    }
  }

  // Sweep axes.
  std::vector<Axis> axes;
  bool sweep_ok = true;
  if (const json* sweep = optional_field("sweep")) {
    std::vector<std::pair<std::string, const json*>> entries;  // (pointer of the axis, key)
    std::vector<std::string> keys;
    if (sweep->is_object()) {
      for (const auto& [key, value] : sweep->items()) {
        entries.emplace_back(pointer_child(at("sweep"), key), &value);
        keys.push_back(key);
      }
    } else if (sweep->is_array()) {
      for (std::size_t i = 0; i < sweep->size(); ++i) {
        const json& element = (*sweep)[i];
        const std::string pointer = pointer_child(at("sweep"), i);
        if (!element.is_object() || element.size() != 1) {
          errors.add(pointer, "sweep axis = " + show(element) +
                                  ": must be an object with one key, the parameter name");
          sweep_ok = false;
          continue;
        }
        entries.emplace_back(pointer_child(pointer, element.begin().key()),
                             &element.begin().value());
        keys.push_back(element.begin().key());
      }
    } else {
      errors.add(at("sweep"), "sweep = " + show(*sweep) +
                                  ": must be an object of axes by parameter name, or an array "
                                  "of one-axis objects");
      sweep_ok = false;
    }
    std::set<std::string> seen;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const auto& [pointer, value] = entries[i];
      const Parameter* parameter = detail::find_point_parameter(keys[i]);
      if (parameter == nullptr) {
        report_unknown(pointer, keys[i], "sweep parameter", names, errors);
        sweep_ok = false;
        continue;
      }
      if (!seen.insert(keys[i]).second) {
        errors.add(pointer, "axis " + keys[i] + " is given twice");
        sweep_ok = false;
        continue;
      }
      if (parameters != nullptr && parameters->is_object() && parameters->contains(keys[i])) {
        errors.add(pointer,
                   "axis " + keys[i] + " is also set in /parameters; give it in one place");
        sweep_ok = false;
      }
      if (auto axis = parse_axis(*parameter, *value, pointer, limits, errors)) {
        axes.push_back(std::move(*axis));
      } else {
        sweep_ok = false;
      }
    }
  }

  // A threshold's stimulus is the last axis, its levels evenly spaced on the range's scale.
  if (threshold && sweep_ok) {
    const Parameter* stimulus = detail::find_point_parameter(threshold->stimulus);
    const std::string stimulus_pointer = pointer_child(at("threshold"), "stimulus");
    bool stimulus_ok = true;
    if (parameters != nullptr && parameters->is_object() &&
        parameters->contains(threshold->stimulus)) {
      errors.add(stimulus_pointer, "stimulus " + threshold->stimulus +
                                       " is also set in /parameters; the threshold varies it");
      stimulus_ok = false;
    }
    for (const Axis& axis : axes) {
      if (axis.parameter == stimulus) {
        errors.add(stimulus_pointer, "stimulus " + threshold->stimulus +
                                         " is also a sweep axis; the threshold varies it");
        stimulus_ok = false;
      }
    }
    if (combine == "zip") {
      errors.add(at("combine"),
                 "combine = \"zip\": a threshold experiment's other axes form a "
                 "grid, one threshold per grid point");
      stimulus_ok = false;
    }
    if (stimulus_ok) {
      Axis axis;
      axis.parameter = stimulus;
      axis.pointer = pointer_child(at("threshold"), "range");
      axis.generator = threshold->axis.scale == analysis::AxisScale::log ? AxisGenerator::logspace
                                                                         : AxisGenerator::linspace;
      axis.first = threshold->axis.low;
      axis.last = threshold->axis.high;
      axis.count = threshold->levels;
      axes.push_back(std::move(axis));
    } else {
      sweep_ok = false;
    }
  }

  // A boundary's plane is the last two axes, x then y, each the trace's finest lattice.
  if (boundary && sweep_ok) {
    bool plane_ok = true;
    const int lattice = analysis::boundary_lattice_points(boundary->settings);
    for (const auto& [name, range, key] : {std::tuple{boundary->x, boundary->x_range, "x"},
                                           std::tuple{boundary->y, boundary->y_range, "y"}}) {
      const std::string parameter_pointer =
          pointer_child(pointer_child(at("boundary"), key), "parameter");
      if (parameters != nullptr && parameters->is_object() && parameters->contains(name)) {
        errors.add(parameter_pointer,
                   name + " is also set in /parameters; the boundary's plane varies it");
        plane_ok = false;
      }
      const Parameter* parameter = detail::find_point_parameter(name);
      for (const Axis& axis : axes) {
        if (axis.parameter == parameter) {
          errors.add(parameter_pointer,
                     name + " is also a sweep axis; the boundary's plane varies it");
          plane_ok = false;
        }
      }
      Axis axis;
      axis.parameter = parameter;
      axis.pointer = pointer_child(pointer_child(at("boundary"), key), "range");
      axis.generator = AxisGenerator::linspace;
      axis.first = range.low;
      axis.last = range.high;
      axis.count = lattice;
      axes.push_back(std::move(axis));
    }
    if (combine == "zip") {
      errors.add(at("combine"),
                 "combine = \"zip\": a boundary experiment's other axes form a grid, one "
                 "boundary per grid point");
      plane_ok = false;
    }
    sweep_ok = plane_ok;
  }

  // Size of the sweep.
  std::int64_t point_count = 1;
  if (sweep_ok && !axes.empty()) {
    if (combine == "zip") {
      const std::int64_t length = axes.front().size();
      bool same = true;
      for (const auto& axis : axes) same = same && axis.size() == length;
      if (!same) {
        std::string lengths;
        for (const auto& axis : axes) {
          if (!lengths.empty()) lengths += ", ";
          lengths += std::string(axis.parameter->name) + " has " + std::to_string(axis.size());
        }
        errors.add(at("sweep"), "combine = \"zip\" needs axes of the same length: " + lengths);
        sweep_ok = false;
      }
      point_count = length;
    } else {
      for (const auto& axis : axes) {
        point_count = saturating_product(point_count, axis.size());
      }
    }
  }
  if (sweep_ok && point_count > limits.max_points) {
    errors.add(at("sweep"), "the sweep has " + std::to_string(point_count) +
                                " points: more than the limit max_points = " +
                                std::to_string(limits.max_points));
    sweep_ok = false;
  }
  if (sweep_ok && threshold) {
    const std::int64_t total = results_total(*threshold, point_count);
    if (total > limits.max_results_per_experiment) {
      errors.add(
          pointer_child(at("threshold"), "trial_budget"),
          std::to_string(point_count / threshold->levels * threshold->thresholds_per_grid_point()) +
              " thresholds x " + std::to_string(threshold->trial_budget) + " trials = " +
              std::to_string(total) + " trials: more than the limit max_results_per_experiment = " +
              std::to_string(limits.max_results_per_experiment) + " per experiment");
    }
  } else if (sweep_ok && (stability || trials || boundary)) {
    const std::int64_t total = saturating_product(point_count, trials.value_or(1));
    if (total > limits.max_results_per_experiment) {
      const std::string what =
          trials ? std::to_string(point_count) + " points x " + std::to_string(*trials) +
                       " trials = " + std::to_string(total) + " trials"
                 : std::to_string(point_count) + " points = " + std::to_string(total) + " analyses";
      errors.add(axes.empty() ? at(trials ? "trials" : "kind") : at("sweep"),
                 what + ": more than the limit max_results_per_experiment = " +
                     std::to_string(limits.max_results_per_experiment) + " per experiment");
    }
  }
  if (sweep_ok && (threshold || boundary)) {
    // What planning its rounds would cost the coordinator (planning_cost.hpp), refused
    // before anything is stored rather than found out by the coordinator running out.
    const Computation computation = threshold ? Computation(*threshold) : Computation(*boundary);
    const PlanningCost cost = planning_cost(computation, point_count);
    const std::string where = threshold ? pointer_child(at("threshold"), "prior")
                                        : pointer_child(at("boundary"), "levels");
    const std::string what =
        threshold ? "its thresholds x levels x prior grid points" : "its points";
    if (cost.bytes > limits.max_planning_bytes) {
      errors.add(where, "planning " + what + " needs about " + std::to_string(cost.bytes >> 20) +
                            " MiB of the coordinator's memory: more than the limit "
                            "max_planning_bytes = " +
                            std::to_string(limits.max_planning_bytes) +
                            " (fewer thresholds, levels or prior points)");
    }
    if (cost.evaluations > limits.max_planning_evaluations) {
      errors.add(where, "planning a round of " + what + " takes about " +
                            std::to_string(cost.evaluations) +
                            " grid evaluations: more than the limit max_planning_evaluations = " +
                            std::to_string(limits.max_planning_evaluations) +
                            " (fewer thresholds, levels, prior points or trials per round)");
    }
  }
  if (sweep_ok) check_controller_parameters(base, table, base_values, axes, at, errors);
  if (errors.size() != errors_before) return std::nullopt;

  // The expansion (first axis slowest in a grid; all axes together in a zip), kept as the
  // axes: point(i) computes a point when it is asked for.
  auto expansion = std::make_shared<SweepExpansion>();
  expansion->base = base;
  expansion->base_values.resize(table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (base_values[i] != nullptr) expansion->base_values[i] = *base_values[i];
  }
  expansion->axes = std::move(axes);
  expansion->zip = combine == "zip";
  expansion->count = point_count;
  spec.document = document;
  spec.document.erase(std::string(kSchemaKey));  // an editor's hint: the same experiment without
  spec.hash = spec_hash(spec.document);
  if (stability) {
    spec.computation = StabilityComputation{};
  } else if (boundary) {
    spec.computation = *boundary;
  } else if (threshold) {
    spec.computation = *threshold;
  } else {
    spec.computation = TrialsComputation{*trials, store};
  }
  for (const auto& axis : expansion->axes) spec.axes.emplace_back(axis.parameter->name);
  spec.expansion = expansion;

  // Every point is checked by the core's rules, one at a time (none is kept), until
  // kMaxCoreErrors different errors are found.
  // A point whose core errors were all seen at an earlier point adds nothing (the pointer of
  // an error depends on the field and the value, which its message shows), so it is not mapped
  // again: a sweep whose half breaks one rule costs one validation per point, no more.
  std::set<std::pair<std::string, std::string>> core_errors_seen;
  std::set<std::pair<std::string, std::string>> field_errors_seen;
  for (std::int64_t index = 0;
       check_points && index < point_count && core_errors_seen.size() < kMaxCoreErrors; ++index) {
    const auto field_errors = core::validate(expansion->point_spec(index));
    bool new_error = false;
    for (const auto& error : field_errors)
      new_error = field_errors_seen.insert({error.field, error.message}).second || new_error;
    if (!new_error) continue;
    for (auto& error : map_field_errors(field_errors, document, expansion->point(index))) {
      error.pointer = prefix + error.pointer;
      if (core_errors_seen.insert({error.pointer, error.message}).second) {
        errors.add(error.pointer, error.message);
      }
    }
  }
  if (errors.size() != errors_before) return std::nullopt;
  return spec;
}

/// The integer top-level fields and their ranges (read_integer's calls below).
struct IntegerField {
  std::string_view name;
  std::int64_t low, high;
};
const IntegerField kIntegerFields[] = {{"trials", 1, kMaxTrialsPerPoint},
                                       {"seed", 0, std::numeric_limits<std::int64_t>::max()},
                                       {"job_size", 1, kMaxJobSize}};

/// The segments of a JSON pointer, unescaped (RFC 6901).
std::vector<std::string> pointer_segments(std::string_view pointer) {
  std::vector<std::string> segments;
  while (pointer.starts_with('/')) {
    pointer.remove_prefix(1);
    const std::size_t end = std::min(pointer.find('/'), pointer.size());
    std::string segment;
    for (std::size_t i = 0; i < end; ++i) {
      if (pointer[i] == '~' && i + 1 < end && (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
        segment += pointer[i + 1] == '0' ? '~' : '/';
        ++i;
      } else {
        segment += pointer[i];
      }
    }
    segments.push_back(std::move(segment));
    pointer.remove_prefix(end);
  }
  return segments;
}

/// The innermost segment of `pointer` that names a field with a known rule, and that rule.
std::pair<std::string, std::string> field_rule_at(std::string_view pointer) {
  const auto segments = pointer_segments(pointer);
  for (std::size_t i = segments.size(); i-- > 0;) {
    const std::string& name = segments[i];
    if (const Parameter* parameter = core::find_parameter(name)) {
      switch (parameter->type) {
        case ParameterType::choice:
          return {name, "one of " + detail::quoted_list(parameter->choices)};
        case ParameterType::integer:
          return {name, "an integer in " + parameter->range.describe()};
        case ParameterType::number: {
          const std::string range = parameter->range.describe();
          return {name,
                  (range.front() == '(' || range.front() == '[' ? "a number in " : "a number ") +
                      range};
        }
      }
    }
    for (const auto& field : kIntegerFields) {
      if (name == field.name) {
        return {name, "an integer in [" + std::to_string(field.low) + ", " +
                          std::to_string(field.high) + "]"};
      }
    }
  }
  return {"", ""};
}

}  // namespace

namespace detail {
std::string field_name_at(std::string_view pointer) { return field_rule_at(pointer).first; }
std::string allowed_values_at(std::string_view pointer) { return field_rule_at(pointer).second; }
}  // namespace detail

SpecInvalid::SpecInvalid(std::vector<SpecError> errors)
    : std::invalid_argument(joined_errors(errors)), errors_(std::move(errors)) {}

ExperimentSpec parse_experiment(const nlohmann::json& document, const SpecLimits& limits) {
  Errors errors;
  auto spec = parse_one(document, "", limits, errors);
  if (!spec) throw SpecInvalid(std::move(errors.list()));
  return std::move(*spec);
}

namespace {

/// The results of a file's experiments in all, from their shapes (fields, axes, counts) with
/// no point validated; nothing if one of them is invalid in its shape (the full parse then
/// reports it).
std::optional<std::int64_t> shape_total(const json& list, const SpecLimits& limits) {
  std::int64_t total = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Errors scratch;
    const auto spec = parse_one(list[i], pointer_child("/experiments", i), limits, scratch, false);
    if (!spec) return std::nullopt;
    total = total > std::numeric_limits<std::int64_t>::max() - spec->results_total()
                ? std::numeric_limits<std::int64_t>::max()
                : total + spec->results_total();
  }
  return total;
}

}  // namespace

std::vector<ExperimentSpec> parse_spec_text(const std::string& text, const SpecLimits& limits) {
  const json document = parse_json_text(text, limits);
  Errors errors;
  std::vector<ExperimentSpec> specs;
  if (document.is_object() && document.contains("experiments")) {
    for (const auto& [key, value] : document.items()) {
      if (key == kSchemaKey) {
        check_schema_reference(value, pointer_child("", key), errors);
      } else if (key != "experiments") {
        report_unknown(pointer_child("", key), key, "field of a file of experiments",
                       {"experiments"}, errors);
      }
    }
    const json& list = document.at("experiments");
    if (!list.is_array() || list.empty()) {
      errors.add("/experiments", "experiments = " + show(list) +
                                     ": must be a non-empty array of experiment objects");
    } else if (static_cast<std::int64_t>(list.size()) > limits.max_experiments) {
      errors.add("/experiments", "the file has " + std::to_string(list.size()) +
                                     " experiments: more than the limit max_experiments = " +
                                     std::to_string(limits.max_experiments));
    } else if (auto total = shape_total(list, limits);
               total && *total > limits.max_results_per_submission) {
      // Refused on the experiments' shapes alone, before any of their points is validated:
      // a file of many at-limit experiments costs no validation of millions of points.
      errors.add("/experiments", "the file's " + std::to_string(list.size()) +
                                     " experiment(s) hold " + std::to_string(*total) +
                                     " results in all: more than the limit "
                                     "max_results_per_submission = " +
                                     std::to_string(limits.max_results_per_submission));
    } else {
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (auto spec = parse_one(list[i], pointer_child("/experiments", i), limits, errors)) {
          specs.push_back(std::move(*spec));
        }
      }
    }
  } else if (auto spec = parse_one(document, "", limits, errors)) {
    specs.push_back(std::move(*spec));
  }
  if (errors.size() == 0) {
    std::int64_t total = 0;
    for (const auto& spec : specs) {
      total = total > std::numeric_limits<std::int64_t>::max() - spec.results_total()
                  ? std::numeric_limits<std::int64_t>::max()
                  : total + spec.results_total();
    }
    if (total > limits.max_results_per_submission) {
      errors.add(specs.size() > 1 ? "/experiments" : "",
                 "the file's " + std::to_string(specs.size()) + " experiment(s) hold " +
                     std::to_string(total) +
                     " results in all: more than the limit max_results_per_submission = " +
                     std::to_string(limits.max_results_per_submission));
    }
  }
  if (errors.size() > 0) throw SpecInvalid(std::move(errors.list()));
  return specs;
}

std::int64_t ExperimentSpec::point_count() const { return expansion ? expansion->count : 0; }

SweepPoint ExperimentSpec::point(std::int64_t index) const {
  if (!expansion)
    throw std::out_of_range("sweep point " + std::to_string(index) +
                            " of an experiment of no points");
  return expansion->point(index);
}

const std::vector<std::string>& point_parameter_names() {
  static const std::vector<std::string> names(detail::point_parameter_names_view().begin(),
                                              detail::point_parameter_names_view().end());
  return names;
}

const std::vector<std::string>& top_level_fields() {
  static const std::vector<std::string> names(kTopLevelFields.begin(), kTopLevelFields.end());
  return names;
}

// linspace and logspace compute each value alone (linspace_value, logspace_value): the
// lazy expansion of an axis gives the same bits as the whole list.
double linspace_value(double a, double b, std::int64_t n, std::int64_t i) {
  if (n == 1) return a;
  if (i + 1 == n) return b;  // exact, whatever the rounding of the steps
  const double step = (b - a) / static_cast<double>(n - 1);
  return a + static_cast<double>(i) * step;  // also for i = 0: a + 0 is +0 for a = -0
}

double logspace_value(double a, double b, std::int64_t n, std::int64_t i) {
  if (n == 1 || i == 0) return a;
  if (i + 1 == n) return b;
  const double log_ratio = std::log(b / a);
  return a * std::exp(log_ratio * static_cast<double>(i) / static_cast<double>(n - 1));
}

std::vector<double> linspace(double a, double b, std::int64_t n) {
  std::vector<double> values;
  if (n <= 0) return values;
  values.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) values.push_back(linspace_value(a, b, n, i));
  return values;
}

std::vector<double> logspace(double a, double b, std::int64_t n) {
  std::vector<double> values;
  if (n <= 0) return values;
  values.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) values.push_back(logspace_value(a, b, n, i));
  return values;
}

std::string fnv1a_hex(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64-bit offset basis
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ULL;  // FNV prime
  }
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i) {
    out[static_cast<std::size_t>(i)] = kDigits[hash & 0xF];
    hash >>= 4;
  }
  return out;
}

std::string spec_hash(const nlohmann::json& document) { return fnv1a_hex(document.dump()); }

namespace {

/// A delay's error from core::validate when the delay itself is in range: then it is the rule
/// that a delay spans at most core::max_delay_intervals control intervals h = 2 dt, broken by
/// a small dt (the delay may be a default the user never set, e.g. a PD rider's tau3 of
/// subject A). Reported at /dt, with the dt that this delay allows.
std::optional<SpecError> delay_intervals_error(const std::string& field,
                                               const core::PointSpec& point, bool delay_given) {
  static const std::set<std::string> kDelays = {"motor_delay", "sensory_delay", "tau1",
                                                "tau2",        "tau3",          "tau4"};
  if (!kDelays.contains(field)) return std::nullopt;
  const double delay = registry_entry(field).get_number(point);
  const double dt = point.trial.dt;
  if (!std::isfinite(delay) || !(delay > 0) || delay > 2.0 || !std::isfinite(dt) || !(dt > 0)) {
    return std::nullopt;
  }
  // The smallest dt of four significant digits at which the delay fits (round(delay / h)
  // <= max_delay_intervals), found upwards from the exact bound delay / (2 (max + 1/2)), as
  // an integer over a power of ten so that it prints as those four digits.
  const double exact = delay / (2.0 * (core::max_delay_intervals + 0.5));
  const double scale = std::pow(10.0, 3.0 - std::floor(std::log10(exact)));
  double digits = std::ceil(exact * scale);
  while (core::delay_intervals(delay, 2.0 * (digits / scale)) > core::max_delay_intervals)
    digits += 1;
  const double lowest = digits / scale;
  const std::string intervals = std::to_string(core::delay_intervals(delay, 2.0 * dt));
  const std::string dt_range = registry_entry("dt").range.describe();
  const std::string dt_rule =
      "dt must be in [" + show(json(lowest)) + ", " + dt_range.substr(dt_range.find(", ") + 2);
  const std::string span = "a delay spans at most " + std::to_string(core::max_delay_intervals) +
                           " control intervals of h = 2 dt";
  if (delay_given) {
    // Reported at the delay, as its other errors (the caller's pointer), naming both ranges.
    return SpecError{"", field + " = " + show(json(delay)) + ": " + span +
                             ", and at dt = " + show(json(dt)) + " this one would span " +
                             intervals + ": it must be in [0, " +
                             show(json(core::max_delay_intervals * 2.0 * dt)) + "] s, or " +
                             dt_rule + " for it"};
  }
  return SpecError{"/dt",
                   "dt = " + show(json(dt)) + ": must be in [" + show(json(lowest)) + ", " +
                       dt_range.substr(dt_range.find(", ") + 2) + " for " + field + " = " +
                       show(json(delay)) + " s (not set in the spec: the default" +
                       std::string(field.starts_with("tau") ? " of the PD rider's subject" : "") +
                       "): " + span + ", and this one would span " + intervals};
}

}  // namespace

std::vector<SpecError> map_field_errors(const std::vector<core::FieldError>& errors,
                                        const nlohmann::json& document, const SweepPoint& point) {
  // Pointer of the axis of `name` (object or array form), with the value's list index or
  // its generator; empty if `name` is not swept.
  auto axis_pointer = [&](const std::string& name) -> std::string {
    const auto sweep = document.find("sweep");
    if (sweep == document.end() || !point.values.contains(name)) return "";
    std::string pointer;
    const json* axis = nullptr;
    if (sweep->is_object() && sweep->contains(name)) {
      pointer = pointer_child("/sweep", name);
      axis = &sweep->at(name);
    } else if (sweep->is_array()) {
      for (std::size_t i = 0; i < sweep->size(); ++i) {
        if ((*sweep)[i].is_object() && (*sweep)[i].contains(name)) {
          pointer = pointer_child(pointer_child("/sweep", i), name);
          axis = &(*sweep)[i].at(name);
        }
      }
    }
    if (axis == nullptr) return "";
    if (axis->is_array()) {
      for (std::size_t k = 0; k < axis->size(); ++k) {
        if ((*axis)[k] == point.values.at(name)) return pointer_child(pointer, k);
      }
    } else if (axis->is_object() && !axis->empty()) {
      return pointer_child(pointer, axis->begin().key());
    }
    return pointer;
  };
  const auto parameters = document.find("parameters");
  auto in_parameters = [&](const std::string& name) {
    return parameters != document.end() && parameters->is_object() && parameters->contains(name);
  };
  std::vector<SpecError> mapped;
  for (const auto& error : errors) {
    const std::string& field = error.field;  // the registry's name, as the spec's
    auto intervals_error = delay_intervals_error(
        field, point.point, in_parameters(field) || !axis_pointer(field).empty());
    if (intervals_error && !intervals_error->pointer.empty()) {
      mapped.push_back(std::move(*intervals_error));
      continue;
    }
    const std::string message = intervals_error ? intervals_error->message : error.message;
    const bool is_noise_part = field.starts_with("noise_") && field != "noise_model";
    std::string pointer = axis_pointer(field);
    if (pointer.empty() && is_noise_part && !in_parameters(field)) pointer = axis_pointer("noise");
    if (pointer.empty() && in_parameters(field)) pointer = pointer_child("/parameters", field);
    if (pointer.empty() && is_noise_part && in_parameters("noise")) {
      pointer = "/parameters/noise";
    }
    if (pointer.empty()) {
      pointer = detail::find_point_parameter(field) != nullptr ? pointer_child("/parameters", field)
                                                               : pointer_child("", field);
    }
    mapped.push_back({pointer, message});
  }
  return mapped;
}

}  // namespace bikeofc::spec
