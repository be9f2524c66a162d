#pragma once
// core's result records on the wire, member by member from core's field lists
// (record_wire.cpp): a trial's result, a point's stability analysis, a block of summarized
// trials. They need no validation of their own: what their values may be is the
// coordinator's to judge (coordinator/result_checks.hpp), which knows the point.

#include "bikeofc.h"  // generated from schemas/bikeofc.idl
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial_result.hpp"
#include "bikeofc/core/trial_summary.hpp"

namespace bikeofc::protocol::wire {

/// Fills the record's members of `wire`; its trial and run_seconds are the caller's.
void to_wire(const core::TrialResult& record, bikeofc_msg_TrialOutcome& wire);
core::TrialResult from_wire(const bikeofc_msg_TrialOutcome& wire);

void to_wire(const core::DiscreteStability& record, bikeofc_msg_SampledStability& wire);
core::DiscreteStability from_wire(const bikeofc_msg_SampledStability& wire);

void to_wire(const core::ContinuousStability& record, bikeofc_msg_ContinuousStability& wire);
core::ContinuousStability from_wire(const bikeofc_msg_ContinuousStability& wire);

void to_wire(const core::TrialBlockSummary& block, bikeofc_msg_TrialBlockSummary& wire);
core::TrialBlockSummary from_wire(const bikeofc_msg_TrialBlockSummary& wire);

}  // namespace bikeofc::protocol::wire
