// Parsing, validation and expansion of experiment specs (experiment_spec.hpp).
// Validation walks the whole document and collects every error before throwing, so that a
// user fixes a spec in one round. Each section of an experiment is read by its own function
// (experiment_sections.hpp); parse_one calls them in order and composes the ExperimentSpec.

#include "bikeofc/spec/experiment_spec.hpp"

#include <limits>
#include <optional>

#include "experiment_sections.hpp"
#include "saturating.hpp"

namespace bikeofc::spec {
namespace {

using detail::Axis;
using detail::Errors;
using detail::ExperimentObject;
using detail::kSchemaKey;
using detail::pointer_child;
using detail::show;
using nlohmann::json;

/// The expansion (first axis slowest in a grid; all axes together in a zip), kept as the
/// axes: point(i) computes a point when it is asked for.
std::shared_ptr<SweepExpansion> make_expansion(const core::PointSpec& base,
                                               const std::vector<const json*>& base_values,
                                               std::vector<Axis> axes, bool zip,
                                               std::int64_t point_count) {
  auto expansion = std::make_shared<SweepExpansion>();
  expansion->base = base;
  expansion->base_values.resize(base_values.size());
  for (std::size_t i = 0; i < base_values.size(); ++i) {
    if (base_values[i] != nullptr) expansion->base_values[i] = *base_values[i];
  }
  expansion->axes = std::move(axes);
  expansion->zip = zip;
  expansion->count = point_count;
  return expansion;
}

/// One experiment at `prefix` of the submitted document; std::nullopt with its errors added if
/// it is invalid. Without `check_points`, only its shape is checked (fields, axes, counts).
std::optional<ExperimentSpec> parse_one(const json& document, const std::string& prefix,
                                        const SpecLimits& limits, Errors& errors,
                                        bool check_points = true) {
  const std::size_t errors_before = errors.size();
  if (!document.is_object()) {
    errors.add(prefix,
               "an experiment must be a JSON object (got " + detail::type_name(document) + ")");
    return std::nullopt;
  }
  const ExperimentObject object{document, prefix, errors};
  detail::check_top_level_keys(object);
  ExperimentSpec spec;
  spec.name = detail::read_name(object);
  core::PointSpec base;
  detail::read_trial_fields(object, limits, base);
  const detail::ComputationSection computation = detail::read_computation(object);
  const detail::RunFields run = detail::read_run_fields(object);
  const std::vector<const json*> base_values = detail::read_base_parameters(object);
  std::optional<std::vector<Axis>> axes = detail::read_sweep(object, limits);
  if (axes && !detail::add_kind_axes(object, computation, run.zip, *axes)) axes.reset();
  const auto point_count =
      axes ? detail::sweep_point_count(object, *axes, run.zip, limits) : std::nullopt;
  if (point_count) {
    detail::check_result_limits(object, computation, *axes, *point_count, limits);
    detail::check_controller_parameters(object, base, base_values, *axes);
  }
  if (errors.size() != errors_before || !point_count) return std::nullopt;

  spec.seed = run.seed;
  spec.job_size = run.job_size;
  spec.document = document;
  spec.document.erase(std::string(kSchemaKey));  // an editor's hint: the same experiment without
  spec.hash = spec_hash(spec.document);
  spec.computation = computation.computation();
  for (const auto& axis : *axes) spec.axes.emplace_back(axis.parameter->name);
  const auto expansion = make_expansion(base, base_values, std::move(*axes), run.zip, *point_count);
  spec.expansion = expansion;
  if (check_points) detail::check_points(object, *expansion);
  if (errors.size() != errors_before) return std::nullopt;
  return spec;
}

/// The results of a file's experiments in all, from their shapes (fields, axes, counts) with
/// no point validated; nothing if one of them is invalid in its shape (the full parse then
/// reports it).
std::optional<std::int64_t> shape_total(const json& list, const SpecLimits& limits) {
  std::int64_t total = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Errors scratch;
    const auto spec = parse_one(list[i], pointer_child("/experiments", i), limits, scratch, false);
    if (!spec) return std::nullopt;
    total = detail::saturating_sum(total, spec->results_total());
  }
  return total;
}

}  // namespace

ExperimentSpec parse_experiment(const nlohmann::json& document, const SpecLimits& limits) {
  Errors errors;
  auto spec = parse_one(document, "", limits, errors);
  if (!spec) throw SpecInvalid(std::move(errors.list()));
  return std::move(*spec);
}

std::vector<ExperimentSpec> parse_spec_text(const std::string& text, const SpecLimits& limits) {
  const json document = parse_json_text(text, limits);
  Errors errors;
  std::vector<ExperimentSpec> specs;
  if (document.is_object() && document.contains("experiments")) {
    for (const auto& [key, value] : document.items()) {
      if (key == kSchemaKey) {
        detail::check_schema_reference(value, pointer_child("", key), errors);
      } else if (key != "experiments") {
        detail::report_unknown(pointer_child("", key), key, "field of a file of experiments",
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
      total = detail::saturating_sum(total, spec.results_total());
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
}  // namespace bikeofc::spec
