#pragma once
// The coordinator's kind template (docs/KINDS.md, "The coordinator layer"): where an
// experiment's jobs come from, specialised by each kind's entry header
// kinds/<kind>/coordinator/<kind>_coordinator.hpp and defined in that folder. The generic code
// (job_plan.cpp, adaptive_rounds.cpp, request_handler.cpp) dispatches on a spec::Computation
// with std::visit and never names a kind.
//
// Each specialisation CoordinatorKind<K> provides
//   accepted(experiment)        what the log says of an accepted experiment's work
// and either a job source, planned a few points at a time by JobCursor (a grid kind):
//   plan_points(id, begin, end, k, job_size, stored)   the jobs of the points [begin, end)
//   job_size(experiment, k)     results per job (optional; without it, 1: a job per result)
// or rounds (an adaptive kind), placed from the stored results by the RoundPlanner:
//   rounds(id, experiment)      its AdaptiveRounds

namespace bikeofc::coordinator {

/// Specialised by each kind (kinds/<kind>/coordinator/<kind>_coordinator.hpp); a kind without
/// one does not compile: CoordinatorKind<...> is incomplete.
template <class Computation>
struct CoordinatorKind;

}  // namespace bikeofc::coordinator
