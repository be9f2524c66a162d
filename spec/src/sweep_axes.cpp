// The sweep of an experiment (experiment_sections.hpp): its axes, each a list of values or a
// linspace or logspace, and the number of points they combine to.

#include <algorithm>
#include <array>
#include <set>
#include <utility>

#include "experiment_sections.hpp"
#include "saturating.hpp"

namespace bikeofc::spec::detail {
namespace {

using nlohmann::json;

/// The generators an axis may name, as to_string(AxisGenerator) spells them.
const std::vector<std::string_view> kGenerators = {to_string(AxisGenerator::linspace),
                                                   to_string(AxisGenerator::logspace)};

/// An axis given as a list of values.
std::optional<Axis> parse_axis_list(Axis axis, const json& spec, const SpecLimits& limits,
                                    Errors& errors) {
  const Parameter& parameter = *axis.parameter;
  const std::string& pointer = axis.pointer;
  const std::string name(parameter.name);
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

/// An axis given as {"linspace": [a, b, n]} or {"logspace": [a, b, n]}: `generator` and its
/// `arguments`.
std::optional<Axis> parse_axis_generator(Axis axis, AxisGenerator kind, const json& arguments,
                                         const SpecLimits& limits, Errors& errors) {
  const Parameter& parameter = *axis.parameter;
  const std::string name(parameter.name);
  const std::string generator(to_string(kind));
  const std::string generator_pointer = pointer_child(axis.pointer, generator);
  if (!parameter.is_numeric()) {
    errors.add(generator_pointer, "axis " + name + ": " + generator +
                                      " needs a numeric parameter; list the values of " + name +
                                      " (" + quoted_list(parameter.choices) + ")");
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
    if (kind == AxisGenerator::logspace && !(ends[i] > 0.0)) {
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
  axis.generator = kind;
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

std::optional<Axis> parse_axis(const Parameter& parameter, const json& spec,
                               const std::string& pointer, const SpecLimits& limits,
                               Errors& errors) {
  Axis axis;
  axis.parameter = &parameter;
  axis.pointer = pointer;
  if (spec.is_array()) return parse_axis_list(std::move(axis), spec, limits, errors);
  const std::string shape =
      "must be a list of values, {\"linspace\": [a, b, n]} or {\"logspace\": [a, b, n]}";
  const auto generator = spec.is_object() && spec.size() == 1
                             ? std::find(kGenerators.begin(), kGenerators.end(), spec.begin().key())
                             : kGenerators.end();
  if (generator == kGenerators.end()) {
    if (spec.is_object() && spec.size() == 1) {
      report_unknown(pointer_child(pointer, spec.begin().key()), spec.begin().key(),
                     "axis generator", kGenerators, errors);
    } else {
      errors.add(pointer,
                 "axis " + std::string(parameter.name) + " = " + show(spec) + ": " + shape);
    }
    return std::nullopt;
  }
  const AxisGenerator kind = *generator == to_string(AxisGenerator::linspace)
                                 ? AxisGenerator::linspace
                                 : AxisGenerator::logspace;
  return parse_axis_generator(std::move(axis), kind, spec.begin().value(), limits, errors);
}

/// An axis as "sweep" gives it: its pointer, its parameter's name and its value.
struct SweepEntry {
  std::string pointer;
  std::string key;
  const json* value;
};

/// The axes of "sweep", an object of axes by parameter name or an array of one-axis objects,
/// in expansion order; false (with the errors) if its shape is wrong.
bool sweep_entries(const ExperimentObject& object, const json& sweep,
                   std::vector<SweepEntry>& entries) {
  const std::string sweep_pointer = object.at("sweep");
  if (sweep.is_object()) {
    for (const auto& [key, value] : sweep.items()) {
      entries.push_back({pointer_child(sweep_pointer, key), key, &value});
    }
    return true;
  }
  if (!sweep.is_array()) {
    object.errors.add(sweep_pointer, "sweep = " + show(sweep) +
                                         ": must be an object of axes by parameter name, or an "
                                         "array of one-axis objects");
    return false;
  }
  bool ok = true;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const json& element = sweep[i];
    const std::string pointer = pointer_child(sweep_pointer, i);
    if (!element.is_object() || element.size() != 1) {
      object.errors.add(pointer, "sweep axis = " + show(element) +
                                     ": must be an object with one key, the parameter name");
      ok = false;
      continue;
    }
    entries.push_back({pointer_child(pointer, element.begin().key()), element.begin().key(),
                       &element.begin().value()});
  }
  return ok;
}

}  // namespace

std::optional<std::vector<Axis>> read_sweep(const ExperimentObject& object,
                                            const SpecLimits& limits) {
  std::vector<Axis> axes;
  const json* sweep = object.optional("sweep");
  if (sweep == nullptr) return axes;
  std::vector<SweepEntry> entries;
  bool ok = sweep_entries(object, *sweep, entries);
  std::set<std::string> seen;
  for (const auto& [pointer, key, value] : entries) {
    const Parameter* parameter = find_point_parameter(key);
    if (parameter == nullptr) {
      report_unknown(pointer, key, "sweep parameter", point_parameter_names_view(), object.errors);
      ok = false;
      continue;
    }
    if (!seen.insert(key).second) {
      object.errors.add(pointer, "axis " + key + " is given twice");
      ok = false;
      continue;
    }
    if (object.sets_parameter(key)) {
      object.errors.add(pointer,
                        "axis " + key + " is also set in /parameters; give it in one place");
      ok = false;
    }
    if (auto axis = parse_axis(*parameter, *value, pointer, limits, object.errors)) {
      axes.push_back(std::move(*axis));
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return axes;
}

std::optional<std::int64_t> sweep_point_count(const ExperimentObject& object,
                                              const std::vector<Axis>& axes, bool zip,
                                              const SpecLimits& limits) {
  std::int64_t point_count = 1;
  if (!axes.empty() && zip) {
    const std::int64_t length = axes.front().size();
    bool same = true;
    for (const auto& axis : axes) same = same && axis.size() == length;
    if (!same) {
      std::string lengths;
      for (const auto& axis : axes) {
        if (!lengths.empty()) lengths += ", ";
        lengths += std::string(axis.parameter->name) + " has " + std::to_string(axis.size());
      }
      object.errors.add(object.at("sweep"),
                        "combine = \"zip\" needs axes of the same length: " + lengths);
      return std::nullopt;
    }
    point_count = length;
  } else {
    for (const auto& axis : axes) point_count = saturating_product(point_count, axis.size());
  }
  if (point_count > limits.max_points) {
    object.errors.add(object.at("sweep"), "the sweep has " + std::to_string(point_count) +
                                              " points: more than the limit max_points = " +
                                              std::to_string(limits.max_points));
    return std::nullopt;
  }
  return point_count;
}

}  // namespace bikeofc::spec::detail
