// The threshold object of a threshold experiment (threshold_object.hpp).

#include "threshold/spec/threshold_object.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "bikeofc/core/check.hpp"
#include "field_reader.hpp"
#include "parameters.hpp"

namespace bikeofc::spec::detail {
namespace {

using nlohmann::json;

struct IntegerRange {
  std::int64_t low, high;
};
constexpr IntegerRange kLevels{5, 1001};
constexpr IntegerRange kTrialBudget{1, 100'000};
constexpr IntegerRange kRoundSize{1, 10'000};
constexpr std::int64_t kDefaultTrialBudget = 10'000;
constexpr double kMaxSlope = 1e6;

const std::vector<std::string_view> kThresholdFields = {
    "stimulus",       "range",        "scale",      "levels",      "target", "direction", "window",
    "interval_width", "trial_budget", "round_size", "credibility", "link",   "prior"};
const std::vector<std::string_view> kThresholdPriorFields = {
    "threshold_points", "slope", "slope_points", "lapse_max", "lapse_points"};

std::optional<analysis::ThresholdPrior> parse_prior(const json& value, const std::string& pointer,
                                                    Reader& read) {
  analysis::ThresholdPrior prior;
  if (!value.is_object()) {
    read.add(pointer, "prior = " + show(value) + ": must be an object of " +
                          quoted_list(kThresholdPriorFields));
    return std::nullopt;
  }
  read.unknown_keys(value, pointer, "field of the prior", kThresholdPriorFields);
  bool ok = true;
  auto integer = [&](std::string_view key, int& field, std::int64_t low, std::int64_t high) {
    if (!value.contains(key)) return;
    const auto v =
        read.integer(value.at(std::string(key)), pointer_child(pointer, key), key, low, high);
    if (v) field = static_cast<int>(*v);
    ok = ok && v.has_value();
  };
  integer("threshold_points", prior.threshold_points, analysis::kMinThresholdPoints,
          analysis::kMaxThresholdPoints);
  integer("slope_points", prior.slope_points, analysis::kMinSlopePoints, analysis::kMaxSlopePoints);
  integer("lapse_points", prior.lapse_points, analysis::kMinLapsePoints, analysis::kMaxLapsePoints);
  if (value.contains("slope")) {
    const json& slope = value.at("slope");
    const std::string slope_pointer = pointer_child(pointer, "slope");
    if (!slope.is_array() || slope.size() != 2) {
      read.add(slope_pointer, "slope = " + show(slope) +
                                  ": must be [min, max], the prior's slopes per axis range");
      ok = false;
    } else {
      const auto low = read.number(slope[0], pointer_child(slope_pointer, std::size_t{0}),
                                   "slope min", 0.0, kMaxSlope, true);
      const auto high = read.number(slope[1], pointer_child(slope_pointer, std::size_t{1}),
                                    "slope max", 0.0, kMaxSlope, true);
      if (low && high && *low > *high) {
        read.add(slope_pointer, "slope = " + show(slope) + ": must have min <= max");
        ok = false;
      } else if (low && high) {
        prior.slope_min = *low;
        prior.slope_max = *high;
      } else {
        ok = false;
      }
    }
  }
  if (value.contains("lapse_max")) {
    const auto v = read.number(value.at("lapse_max"), pointer_child(pointer, "lapse_max"),
                               "lapse_max", 0.0, 0.2, false);
    if (v) prior.lapse_max = *v;
    ok = ok && v.has_value();
  }
  if (!ok) return std::nullopt;
  if (const auto problem = prior.error()) {
    read.add(pointer, *problem);
    return std::nullopt;
  }
  return prior;
}

}  // namespace

const std::vector<std::string_view>& threshold_fields() { return kThresholdFields; }
const std::vector<std::string_view>& threshold_prior_fields() { return kThresholdPriorFields; }

}  // namespace bikeofc::spec::detail

namespace bikeofc::spec {

namespace {

using nlohmann::json;

json integer(std::string description, std::int64_t low, std::int64_t high, std::int64_t fallback) {
  return json{{"description", std::move(description)},
              {"type", "integer"},
              {"minimum", low},
              {"maximum", high},
              {"default", fallback}};
}

json open_unit(std::string description) {
  return json{{"description", std::move(description)},
              {"type", "number"},
              {"exclusiveMinimum", 0},
              {"exclusiveMaximum", 1}};
}

/// The properties of the threshold's "prior" object.
json prior_schema_properties() {
  const analysis::ThresholdPrior prior;
  json properties;
  properties["threshold_points"] =
      integer("Threshold cells tiling the range.", analysis::kMinThresholdPoints,
              analysis::kMaxThresholdPoints, prior.threshold_points);
  properties["slope"] = {
      {"description", "[min, max] of the log-uniform slope prior, per axis range."},
      {"type", "array"},
      {"items", {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", detail::kMaxSlope}}},
      {"minItems", 2},
      {"maxItems", 2},
      {"default", {prior.slope_min, prior.slope_max}}};
  properties["slope_points"] = integer("Slope values.", analysis::kMinSlopePoints,
                                       analysis::kMaxSlopePoints, prior.slope_points);
  properties["lapse_max"] = {{"description", "The largest lapse rate of the prior."},
                             {"type", "number"},
                             {"minimum", 0},
                             {"maximum", analysis::kMaxLapse},
                             {"default", prior.lapse_max}};
  properties["lapse_points"] = integer("Lapse values on [0, lapse_max].", analysis::kMinLapsePoints,
                                       analysis::kMaxLapsePoints, prior.lapse_points);
  return properties;
}

}  // namespace

nlohmann::json detail::SpecKind<ThresholdComputation>::object_schema() {
  const ThresholdComputation defaults;
  const json prior_properties = prior_schema_properties();
  json properties;
  properties["stimulus"] = {
      {"description",
       "The numeric point parameter whose threshold is sought; not also in parameters or sweep."},
      {"type", "string"}};
  properties["range"] = {{"description", "[low, high]: the stimulus's range, low < high."},
                         {"type", "array"},
                         {"items", {{"type", "number"}}},
                         {"minItems", 2},
                         {"maxItems", 2}};
  properties["scale"] = {{"description", "Levels evenly spaced in x (linear) or in ln x (log)."},
                         {"type", "string"},
                         {"enum", {"linear", "log"}},
                         {"default", "linear"}};
  properties["levels"] = integer("Candidate stimulus levels on the range, ends included.",
                                 detail::kLevels.low, detail::kLevels.high, defaults.levels);
  properties["target"] = open_unit("The skid probability at the threshold.");
  properties["direction"] = {
      {"description", "Whether skids rise or fall with the stimulus (one-sided threshold)."},
      {"type", "string"},
      {"enum", {"rising", "falling"}},
      {"default", "rising"}};
  properties["window"] = {
      {"description",
       "Two-sided: a falling edge on [low, inside] and a rising edge on [inside, high]."},
      {"type", "object"},
      {"additionalProperties", false},
      {"required", {"inside"}},
      {"properties", {{"inside", {{"type", "number"}}}}}};
  properties["interval_width"] = {
      {"description", "Stop a threshold when its interval is this narrow (stimulus units)."},
      {"type", "number"},
      {"exclusiveMinimum", 0}};
  properties["trial_budget"] =
      integer("Stop a threshold after this many trials.", detail::kTrialBudget.low,
              detail::kTrialBudget.high, detail::kDefaultTrialBudget);
  properties["round_size"] = integer("Trials per threshold per round.", detail::kRoundSize.low,
                                     detail::kRoundSize.high, defaults.round_size);
  properties["credibility"] = open_unit("Of the equal-tailed credible interval.");
  properties["credibility"]["default"] = defaults.credibility;
  properties["link"] = {{"description", "The sigmoid F: logistic, or weibull (Gumbel CDF)."},
                        {"type", "string"},
                        {"enum", {"logistic", "weibull"}},
                        {"default", "logistic"}};
  properties["prior"] = {{"description", "The grid prior over (threshold, slope, lapse)."},
                         {"type", "object"},
                         {"additionalProperties", false},
                         {"properties", prior_properties}};
  // Every field the parser reads has its schema, and no other.
  for (const std::string_view field : detail::kThresholdFields) {
    BIKEOFC_CHECK(properties.contains(field), "no schema for threshold." + std::string(field));
  }
  BIKEOFC_CHECK(properties.size() == detail::kThresholdFields.size() &&
                    prior_properties.size() == detail::kThresholdPriorFields.size(),
                "the threshold schema lists a field the parser does not read");
  return {{"description",
           "A threshold experiment's stimulus, target and stopping rule (docs/ADAPTIVE.md). "
           "Give interval_width, trial_budget or both."},
          {"type", "object"},
          {"additionalProperties", false},
          {"required", {"stimulus", "range", "target"}},
          {"properties", properties}};
}

}  // namespace bikeofc::spec

namespace bikeofc::spec::detail {

namespace {

/// "stimulus", "scale" and "range": the axis of candidate levels. Whether the range is valid.
bool read_stimulus_axis(const json& value, Reader& read, ThresholdComputation& threshold) {
  const Parameter* stimulus = nullptr;
  if (const json* name = read.require(value, "stimulus")) {
    std::vector<std::string_view> numeric;
    for (const std::string_view candidate : point_parameter_names_view()) {
      if (find_point_parameter(candidate)->type == ParameterType::number) {
        numeric.push_back(candidate);
      }
    }
    if (auto chosen = read.choice(*name, read.at("stimulus"), "stimulus", numeric)) {
      stimulus = find_point_parameter(*chosen);
      threshold.stimulus = *chosen;
    }
  }
  if (const json* scale = Reader::field(value, "scale")) {
    if (auto chosen = read.choice(*scale, read.at("scale"), "scale", {"linear", "log"})) {
      threshold.axis.scale =
          *chosen == "log" ? analysis::AxisScale::log : analysis::AxisScale::linear;
    }
  }
  const json* range = read.require(value, "range");
  if (range == nullptr) return false;
  if (!range->is_array() || range->size() != 2) {
    read.add(read.at("range"),
             "range = " + show(*range) + ": must be [low, high], the stimulus's two ends");
    return false;
  }
  if (stimulus == nullptr) return false;
  bool range_ok = true;
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string end_pointer = pointer_child(read.at("range"), i);
    const json& end = (*range)[i];
    if (!end.is_number() || !stimulus->range.contains(end.get<double>())) {
      read.add(end_pointer, threshold.stimulus + " = " + show(end) + ": must be a number in " +
                                stimulus->range.describe());
      range_ok = false;
    }
  }
  if (!range_ok) return false;
  threshold.axis.low = (*range)[0].get<double>();
  threshold.axis.high = (*range)[1].get<double>();
  if (const auto problem = threshold.axis.error()) {
    read.add(read.at("range"), "range = " + show(*range) + ": " + *problem);
    return false;
  }
  return true;
}

/// "levels", "target", "link" and "direction": the levels and the psychometric function.
void read_levels_and_shape(const json& value, Reader& read, ThresholdComputation& threshold) {
  if (const json* levels = Reader::field(value, "levels")) {
    if (auto v = read.integer(*levels, read.at("levels"), "levels", kLevels.low, kLevels.high))
      threshold.levels = *v;
  }
  if (const json* target = read.require(value, "target")) {
    if (auto v = read.number(*target, read.at("target"), "target", 0.0, 1.0, true)) {
      threshold.shape.target = *v;
    }
  }
  if (const json* link = Reader::field(value, "link")) {
    if (auto chosen = read.choice(*link, read.at("link"), "link", {"logistic", "weibull"})) {
      threshold.shape.link = *analysis::parse_psychometric_link(*chosen);
    }
  }
  if (const json* direction = Reader::field(value, "direction")) {
    if (Reader::field(value, "window") != nullptr) {
      read.add(read.at("direction"),
               "direction: a window has both (falling below window.inside, rising above); give "
               "\"direction\" or \"window\", not both");
    } else if (auto chosen = read.choice(*direction, read.at("direction"), "direction",
                                         {"rising", "falling"})) {
      threshold.shape.direction =
          *chosen == "falling" ? analysis::SkidDirection::falling : analysis::SkidDirection::rising;
    }
  }
}

/// "window": two edges, falling below and rising above `inside`, a point of a valid range.
void read_window(const json& value, Reader& read, bool range_ok, ThresholdComputation& threshold) {
  const json* window = Reader::field(value, "window");
  if (window == nullptr) return;
  const std::string window_pointer = read.at("window");
  if (!window->is_object() || window->size() != 1 || !window->contains("inside")) {
    read.add(window_pointer, "window = " + show(*window) +
                                 ": must be {\"inside\": x}, a stimulus inside the window");
    return;
  }
  if (!range_ok) return;
  const std::string inside_pointer = pointer_child(window_pointer, "inside");
  const auto inside = read.number(window->at("inside"), inside_pointer, "window.inside",
                                  threshold.axis.low, threshold.axis.high, true);
  if (!inside) return;
  // Each edge needs levels of its own on its side of `inside`.
  const double u = threshold.axis.to_unit(*inside);
  const double step = 1.0 / static_cast<double>(threshold.levels - 1);
  if (u < 2.0 * step || u > 1.0 - 2.0 * step) {
    read.add(inside_pointer, "window.inside = " + show(window->at("inside")) +
                                 ": must leave at least 3 of the " +
                                 std::to_string(threshold.levels) +
                                 " levels on each side (more levels, or a point nearer "
                                 "the middle of the range)");
  } else {
    threshold.window_inside = *inside;
  }
}

/// "interval_width", "trial_budget", "round_size" and "credibility": when to stop, and how
/// many trials a round places.
void read_stopping(const json& value, const std::string& pointer, Reader& read, bool range_ok,
                   ThresholdComputation& threshold) {
  const json* width = Reader::field(value, "interval_width");
  const json* budget = Reader::field(value, "trial_budget");
  if (width == nullptr && budget == nullptr) {
    read.add(pointer, "give \"interval_width\", \"trial_budget\" or both: when to stop");
  }
  if (width != nullptr && range_ok) {
    threshold.interval_width = read.number(*width, read.at("interval_width"), "interval_width", 0.0,
                                           threshold.axis.high - threshold.axis.low, true);
  }
  threshold.trial_budget = kDefaultTrialBudget;
  if (budget != nullptr) {
    if (auto v = read.integer(*budget, read.at("trial_budget"), "trial_budget", kTrialBudget.low,
                              kTrialBudget.high)) {
      threshold.trial_budget = *v;
    }
  }
  if (const json* round = Reader::field(value, "round_size")) {
    if (auto v = read.integer(*round, read.at("round_size"), "round_size", kRoundSize.low,
                              kRoundSize.high)) {
      threshold.round_size = *v;
    }
  }
  if (const json* credibility = Reader::field(value, "credibility")) {
    if (auto v = read.number(*credibility, read.at("credibility"), "credibility", 0.0, 1.0, true)) {
      threshold.credibility = *v;
    }
  }
}

}  // namespace

std::optional<ThresholdComputation> parse_threshold(const json& value, const std::string& pointer,
                                                    std::vector<SpecError>& errors) {
  const std::size_t errors_before = errors.size();
  Reader read(pointer, errors);
  if (!value.is_object()) {
    read.add(pointer, "threshold = " + show(value) +
                          ": must be an object with \"stimulus\", "
                          "\"range\" and \"target\"");
    return std::nullopt;
  }
  read.unknown_keys(value, pointer, "field of the threshold", kThresholdFields);
  ThresholdComputation threshold;
  const bool range_ok = read_stimulus_axis(value, read, threshold);
  read_levels_and_shape(value, read, threshold);
  read_window(value, read, range_ok, threshold);
  read_stopping(value, pointer, read, range_ok, threshold);
  if (const json* prior = Reader::field(value, "prior")) {
    if (auto v = parse_prior(*prior, read.at("prior"), read)) threshold.prior = *v;
  }
  if (errors.size() != errors_before) return std::nullopt;
  return threshold;
}

}  // namespace bikeofc::spec::detail
