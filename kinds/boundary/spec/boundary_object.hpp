#pragma once
// The "boundary" object of a "kind": "boundary" experiment (docs/ADAPTIVE.md):
//
//   "boundary": {
//     "x": {"parameter": "kb1", "range": [0, 30]},   numeric point parameters, not in
//     "y": {"parameter": "kb2", "range": [0, 10]},   parameters or sweep; low < high
//     "coarse_points": 17,                            the coarse grid per axis, [2, 1025]
//     "levels": 3                                     halvings of its spacing, [0, 10]
//   }
//
// The finest lattice, (coarse_points - 1) 2^levels + 1 per axis, has at most 2049 points.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bikeofc/spec/computation.hpp"
#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec::detail {

/// The keys of the boundary object, for the schema and "did you mean".
const std::vector<std::string_view>& boundary_fields();

/// Reads the boundary object at `pointer`, adding one SpecError per broken rule (the field,
/// its value and what is allowed). std::nullopt when any rule is broken.
std::optional<BoundaryComputation> parse_boundary(const nlohmann::json& value,
                                                  const std::string& pointer,
                                                  std::vector<SpecError>& errors);

}  // namespace bikeofc::spec::detail
