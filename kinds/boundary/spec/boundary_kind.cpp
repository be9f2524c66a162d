// The boundary kind's spec (boundary_spec.hpp): the "boundary" object instead of a trial
// count, the plane's two axes it adds to the sweep, and what planning its levels costs. Its
// results are analyses, counted as a stability experiment's.

#include <nlohmann/json.hpp>
#include <tuple>

#include "bikeofc/core/point_stability.hpp"
#include "boundary/spec/boundary_object.hpp"
#include "experiment_sections.hpp"
#include "saturating.hpp"

namespace bikeofc::spec {

using nlohmann::json;
using BoundarySpec = detail::SpecKind<BoundaryComputation>;

std::optional<std::int64_t> BoundarySpec::read_trials(const detail::ExperimentObject& object) {
  if (const json* value = object.optional("trials")) {
    object.errors.add(object.at("trials"),
                      "trials = " + detail::show(*value) +
                          ": a boundary experiment analyses points, it runs no trials "
                          "(leave \"trials\" out)");
  }
  return std::nullopt;
}

/// "boundary": a boundary experiment traces a stable region's boundary (docs/ADAPTIVE.md); its
/// object names the plane's two parameters, which become the sweep's last two axes.
void BoundarySpec::read_section(const detail::ExperimentObject& object,
                                detail::ComputationSection& section) {
  if (section.is(BoundaryComputation::kName)) {
    if (const json* value = object.require("boundary")) {
      if (auto boundary =
              detail::parse_boundary(*value, object.at("boundary"), object.errors.list()))
        section.object = std::move(*boundary);
    }
  } else if (object.optional("boundary") != nullptr) {
    object.errors.add(object.at("boundary"),
                      "boundary: only a \"kind\": \"boundary\" experiment has one (add \"kind\": "
                      "\"boundary\")");
  }
}

BoundaryComputation BoundarySpec::computation(const detail::ComputationSection& section) {
  return std::get<BoundaryComputation>(*section.object);
}

std::optional<BoundaryComputation> BoundarySpec::stored(
    std::optional<std::int64_t> trials_per_point, std::string_view spec_json) {
  if (trials_per_point) return std::nullopt;
  const auto object = detail::stored_object(spec_json, "boundary");
  if (!object) return std::nullopt;
  std::vector<SpecError> errors;
  return detail::parse_boundary(*object, "/boundary", errors);
}

/// At most one analysis per point, as a stability experiment.
std::optional<detail::ResultsCount> BoundarySpec::results_count(
    const detail::ExperimentObject& object, const detail::ComputationSection& section,
    const std::vector<detail::Axis>& axes, std::int64_t point_count) {
  if (!section.object) return std::nullopt;
  return detail::SpecKind<StabilityComputation>::results_count(object, section, axes, point_count);
}

/// The plane is the last two axes, x then y, each the trace's finest lattice.
bool BoundarySpec::add_axes(const detail::ExperimentObject& object,
                            const BoundaryComputation& boundary, bool zip,
                            std::vector<detail::Axis>& axes) {
  bool plane_ok = true;
  const int lattice = analysis::boundary_lattice_points(boundary.settings);
  for (const auto& [name, range, key] : {std::tuple{boundary.x, boundary.x_range, "x"},
                                         std::tuple{boundary.y, boundary.y_range, "y"}}) {
    const std::string plane_pointer = detail::pointer_child(object.at("boundary"), key);
    const std::string parameter_pointer = detail::pointer_child(plane_pointer, "parameter");
    if (object.sets_parameter(name)) {
      object.errors.add(parameter_pointer,
                        name + " is also set in /parameters; the boundary's plane varies it");
      plane_ok = false;
    }
    const detail::Parameter* parameter = detail::find_point_parameter(name);
    if (detail::is_axis(parameter, axes)) {
      object.errors.add(parameter_pointer,
                        name + " is also a sweep axis; the boundary's plane varies it");
      plane_ok = false;
    }
    detail::Axis axis;
    axis.parameter = parameter;
    axis.pointer = detail::pointer_child(plane_pointer, "range");
    axis.generator = detail::AxisGenerator::linspace;
    axis.first = range.low;
    axis.last = range.high;
    axis.count = lattice;
    axes.push_back(std::move(axis));
  }
  if (zip) {
    object.errors.add(object.at("combine"),
                      "combine = \"zip\": a boundary experiment's other axes form a grid, one "
                      "boundary per grid point");
    plane_ok = false;
  }
  return plane_ok;
}

/// planning_cost.hpp gives the terms.
PlanningCost BoundarySpec::planning_cost(const BoundaryComputation& boundary,
                                         std::int64_t point_count) {
  const auto times = detail::positive_product;
  PlanningCost cost;
  cost.bytes = detail::saturating_sum(
      times(point_count, static_cast<std::int64_t>(8 + sizeof(core::PointStability))),
      times(boundary.plane_points(), 64));
  cost.evaluations = times(point_count, 4);
  return cost;
}

detail::PlanningLimitsAt BoundarySpec::planning_limits_at(const detail::ExperimentObject& object) {
  return {detail::pointer_child(object.at("boundary"), "levels"), "its points"};
}

}  // namespace bikeofc::spec
