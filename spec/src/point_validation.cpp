// Each point of an experiment checked by core's rules (core::validate), its errors mapped to
// the place of the spec that sets the field (experiment_sections.hpp, map_field_errors).

#include <cmath>
#include <set>
#include <utility>

#include "bikeofc/core/controller_spec.hpp"
#include "bikeofc/core/point_spec.hpp"
#include "experiment_sections.hpp"

namespace bikeofc::spec {
namespace {

using detail::pointer_child;
using detail::registry_entry;
using detail::show;
using nlohmann::json;

/// The different core errors after which the points are checked no further.
constexpr std::size_t kMaxCoreErrors = 50;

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

/// The pointer of the axis of `name` in `document` (object or array form), with the value's
/// list index at `point` or its generator; empty if `name` is not swept.
std::string axis_pointer(const json& document, const SweepPoint& point, const std::string& name) {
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
}

}  // namespace

std::vector<SpecError> map_field_errors(const std::vector<core::FieldError>& errors,
                                        const nlohmann::json& document, const SweepPoint& point) {
  auto in_parameters = [&](const std::string& name) {
    return detail::sets_parameter(document, name);
  };
  auto axis_of = [&](const std::string& name) { return axis_pointer(document, point, name); };
  std::vector<SpecError> mapped;
  for (const auto& error : errors) {
    const std::string& field = error.field;  // the registry's name, as the spec's
    auto intervals_error =
        delay_intervals_error(field, point.point, in_parameters(field) || !axis_of(field).empty());
    if (intervals_error && !intervals_error->pointer.empty()) {
      mapped.push_back(std::move(*intervals_error));
      continue;
    }
    const std::string message = intervals_error ? intervals_error->message : error.message;
    const bool is_noise_part = field.starts_with("noise_") && field != "noise_model";
    std::string pointer = axis_of(field);
    if (pointer.empty() && is_noise_part && !in_parameters(field)) pointer = axis_of("noise");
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

namespace detail {

// Every point is checked by the core's rules, one at a time (none is kept), until
// kMaxCoreErrors different errors are found.
// A point whose core errors were all seen at an earlier point adds nothing (the pointer of
// an error depends on the field and the value, which its message shows), so it is not mapped
// again: a sweep whose half breaks one rule costs one validation per point, no more.
void check_points(const ExperimentObject& object, const SweepExpansion& expansion) {
  std::set<std::pair<std::string, std::string>> core_errors_seen;
  std::set<std::pair<std::string, std::string>> field_errors_seen;
  for (std::int64_t index = 0; index < expansion.count && core_errors_seen.size() < kMaxCoreErrors;
       ++index) {
    const auto field_errors = core::validate(expansion.point_spec(index));
    bool new_error = false;
    for (const auto& error : field_errors)
      new_error = field_errors_seen.insert({error.field, error.message}).second || new_error;
    if (!new_error) continue;
    for (auto& error : map_field_errors(field_errors, object.document, expansion.point(index))) {
      error.pointer = object.prefix + error.pointer;
      if (core_errors_seen.insert({error.pointer, error.message}).second) {
        object.errors.add(error.pointer, error.message);
      }
    }
  }
}

}  // namespace detail
}  // namespace bikeofc::spec
