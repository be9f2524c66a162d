#pragma once
// Lazy expansion of a sweep (experiment_spec.hpp, ExperimentSpec::point): the axes as the
// spec gave them (a list, or the three numbers of a linspace or logspace) and the base
// point, from which point(i) computes sweep point i on demand. Memory is that of the axes'
// lists (bounded by the spec's text), never proportional to the number of points.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/core/point_spec.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "parameters.hpp"

namespace bikeofc::spec {

namespace detail {

/// How an axis gives its values.
enum class AxisGenerator { list, linspace, logspace };
std::string_view to_string(AxisGenerator generator);

struct Axis {
  const Parameter* parameter = nullptr;
  std::string pointer;  // of the axis' value, e.g. /sweep/speed_fraction
  AxisGenerator generator = AxisGenerator::list;
  std::vector<nlohmann::json> values;  // list only
  double first = 0, last = 0;          // linspace and logspace only: a and b
  std::int64_t count = 0;              // linspace and logspace only: n

  std::int64_t size() const;
  /// Value `i` in [0, size()): for a generator, exactly linspace(a, b, n)[i] or
  /// logspace(a, b, n)[i] (experiment_spec.hpp), computed alone.
  nlohmann::json value(std::int64_t i) const;
};

}  // namespace detail

struct SweepExpansion {
  core::PointSpec base;                     // the model and trial fields of the experiment
  std::vector<nlohmann::json> base_values;  // by core::parameters() index; null: not given
  std::vector<detail::Axis> axes;           // in expansion order
  bool zip = false;                         // combine "zip"; otherwise "grid"
  std::int64_t count = 0;                   // the number of points

  /// The index of each axis' value at point `index` (the first axis slowest in a grid).
  std::vector<std::int64_t> choices(std::int64_t index) const;
  /// The resolved point alone (what validation checks, without building `values`).
  core::PointSpec point_spec(std::int64_t index) const;
  SweepPoint point(std::int64_t index) const;
};

}  // namespace bikeofc::spec
