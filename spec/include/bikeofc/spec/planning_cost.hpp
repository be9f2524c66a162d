#pragma once
// What planning an adaptive experiment's rounds costs the coordinator, estimated from the
// spec alone before it is accepted (SpecLimits::max_planning_bytes and
// max_planning_evaluations), so that no legal spec can exhaust the coordinator's memory
// (the shipped MemoryMax is 2 GB) or hold its planner for minutes, at acceptance or at
// every restart.
//
// Each adaptive kind gives its own (SpecKind<K>::planning_cost in
// kinds/<kind>/spec/<kind>_kind.cpp).
// A threshold experiment (kinds/threshold/coordinator/threshold_rounds.cpp,
// analysis/threshold_posterior.hpp):
//   grid points G = threshold_points x slope_points x lapse_points of the prior;
//   bytes       = edges x levels x G x 3 x 8          the model grid's P(skid), ln P(skid),
//                                                      ln P(survive) per level, per edge
//               + thresholds x G x 2 x 8              each threshold's log posterior and
//                                                      weights
//               + G x 2 x 8                           the placement's fantasy posterior
//               + thresholds x (levels x 8 + 1 KiB)   the rest of a threshold's state
//               + trials x 24                         the stored outcomes a round reads
//   evaluations = thresholds x round trials x levels x G   of one round's Psi placement (each
//                                                      trial of a round scans every level's
//                                                      expected entropy over the grid).
// A boundary experiment (kinds/boundary/coordinator/boundary_rounds.cpp): the analyses a round
// reads and a plane's lattice, bytes = points x (8 + sizeof(core::PointStability)) + lattice
// points x 64; its evaluations (a replay of the trace per grid point) are points x 4.
// A trials or stability sweep is planned a few points at a time (JobCursor): constant memory,
// 0 here.

#include <cstdint>

#include "bikeofc/spec/computation.hpp"

namespace bikeofc::spec {

struct PlanningCost {
  std::int64_t bytes = 0;        // the planner's memory, upper bound
  std::int64_t evaluations = 0;  // grid-point evaluations of one round's planning
};

/// The cost of planning an experiment of `computation` over `point_count` sweep points
/// (saturating at INT64_MAX).
PlanningCost planning_cost(const Computation& computation, std::int64_t point_count);

}  // namespace bikeofc::spec
