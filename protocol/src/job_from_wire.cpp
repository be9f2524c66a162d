// The job plane's samples off the wire, validated: a job's assignment and its result. The
// shape of a result is checked here (its outcome of its work's kind, the trials of its range
// in order, summary blocks that tile it); the plausibility of its values is the
// coordinator's (coordinator/result_checks.hpp), which knows the point.

#include <algorithm>
#include <bit>
#include <variant>

#include "record_wire.hpp"
#include "wire_format.hpp"

namespace bikeofc::protocol::wire {

namespace {

FromWire<JobWork> work_from_wire(const bikeofc_msg_JobWork& wire) {
  switch (wire._d) {
    case bikeofc_msg_JOB_TRIALS: {
      const bikeofc_msg_TrialRange& trials = wire._u.trials;
      if (trials.first_trial < 0)
        return Refusal{"first_trial = " + std::to_string(trials.first_trial) + ": must be >= 0"};
      if (trials.count <= 0 || trials.count > max_job_trials)
        return Refusal{"count = " + std::to_string(trials.count) + ": must be in [1, " +
                       std::to_string(max_job_trials) + "]"};
      if (trials.summarize && core::block_start(trials.first_trial) != trials.first_trial)
        return Refusal{"first_trial = " + std::to_string(trials.first_trial) +
                       ": a summarized range starts at a multiple of " +
                       std::to_string(core::kSummaryBlockTrials)};
      return TrialRange{trials.first_trial, trials.count, trials.summarize};
    }
    case bikeofc_msg_JOB_STABILITY:
      return PointAnalysis{};
    case bikeofc_msg_JOB_TRIAL_SUMMARY:
      break;  // an outcome's kind, not a work's: a summarized range is JOB_TRIALS
  }
  return Refusal{"unknown job kind " + std::to_string(static_cast<int>(wire._d))};
}

}  // namespace

FromWire<JobAssignment> WireFormat<JobAssignment>::from_wire(const Wire& w) {
  if (auto refusal = wrong_version(w.protocol_version)) return *refusal;
  if (w.slot < 0) return Refusal{"slot = " + std::to_string(w.slot) + ": must be >= 0"};
  if (w.point < 0) return Refusal{"point = " + std::to_string(w.point) + ": must be >= 0"};
  FromWire<JobWork> work = work_from_wire(w.work);
  if (!work) return work.refusal();
  JobAssignment m;
  m.worker_id = from_wire_string(w.worker_id);
  m.slot = w.slot;
  m.coordinator_id = from_wire_string(w.coordinator_id);
  m.assignment_id = w.assignment_id;
  m.experiment_id = w.experiment_id;
  m.point = w.point;
  m.seed = w.seed;
  m.work = *work;
  m.point_json = from_wire_string(w.point_json);
  m.nonce = w.nonce;
  return m;
}

namespace {

// An ok result holds its work's trials, in order from first_trial; an analysis has none (a
// failed one is sent as no trials, of either kind).
FromWire<JobOutcome> trials_from_wire(const bikeofc_msg_TrialOutcomeSeq& sequence,
                                      const JobWork& work, bool ok) {
  const auto* range = std::get_if<TrialRange>(&work);
  if (ok && range != nullptr && range->summarize)
    return Refusal{"ok result with trials for a summarized range (it returns summary blocks)"};
  if ((range == nullptr && sequence._length > 0) ||
      (ok && (range == nullptr || sequence._length != static_cast<std::uint32_t>(range->count)))) {
    return Refusal{std::string(ok ? "ok" : "failed") + " result with " +
                   std::to_string(sequence._length) + " trials for " +
                   (range ? "count " + std::to_string(range->count) : std::string("an analysis"))};
  }
  std::vector<TrialOutcome> trials;
  trials.reserve(sequence._length);
  for (std::uint32_t i = 0; i < sequence._length; ++i) {
    const bikeofc_msg_TrialOutcome& outcome = sequence._buffer[i];
    if (outcome.trial != range->first_trial + i) {
      return Refusal{"trial " + std::to_string(outcome.trial) + " out of order (expected " +
                     std::to_string(range->first_trial + i) + ")"};
    }
    trials.push_back({outcome.trial, from_wire(outcome), outcome.run_seconds});
  }
  return trials;
}

// Why `blocks` are not the summary of the trials `range` names: they must tile it in order,
// each within one block of core::kSummaryBlockTrials trials and starting at its start (or at
// the range's), with bitmaps and counts that agree.
std::optional<Refusal> misshapen_blocks(const std::vector<core::TrialBlockSummary>& blocks,
                                        const TrialRange& range) {
  std::int64_t next = range.first_trial;
  const std::int64_t end = range.first_trial + range.count;
  for (const core::TrialBlockSummary& block : blocks) {
    const std::int64_t block_end =
        std::min(core::block_start(next) + core::kSummaryBlockTrials, end);
    if (block.first_trial != next || block.trials != block_end - next) {
      return Refusal{"block at trial " + std::to_string(block.first_trial) + " of " +
                     std::to_string(block.trials) + " trials: expected " + std::to_string(next) +
                     " of " + std::to_string(block_end - next)};
    }
    const std::uint64_t within =
        block.trials == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << block.trials) - 1;
    if ((block.skid_bits & ~within) != 0 || (block.fell_bits & ~block.skid_bits) != 0 ||
        std::popcount(block.skid_bits) != block.skids ||
        std::popcount(block.fell_bits) != block.falls) {
      return Refusal{"block at trial " + std::to_string(block.first_trial) +
                     ": skids, falls and their bitmaps disagree (falls must be skids, bits "
                     "within its " +
                     std::to_string(block.trials) + " trials)"};
    }
    next = block_end;
  }
  if (next != end) {
    return Refusal{"blocks end at trial " + std::to_string(next) + ", the range at " +
                   std::to_string(end)};
  }
  return std::nullopt;
}

FromWire<JobOutcome> blocks_from_wire(const bikeofc_msg_TrialBlockSummarySeq& sequence,
                                      const JobWork& work, bool ok) {
  const auto* range = std::get_if<TrialRange>(&work);
  if (!ok || range == nullptr || !range->summarize)
    return Refusal{"summary blocks for a job that is not a summarized trial range (or failed)"};
  // At most one block per trial: a bound before anything is allocated.
  if (sequence._length > static_cast<std::uint32_t>(range->count)) {
    return Refusal{std::to_string(sequence._length) + " blocks for " +
                   std::to_string(range->count) + " trials"};
  }
  std::vector<core::TrialBlockSummary> blocks;
  blocks.reserve(sequence._length);
  for (std::uint32_t i = 0; i < sequence._length; ++i)
    blocks.push_back(from_wire(sequence._buffer[i]));
  if (auto refusal = misshapen_blocks(blocks, *range)) return *refusal;
  return blocks;
}

FromWire<JobOutcome> stability_from_wire(const bikeofc_msg_StabilityOutcome& wire,
                                         const JobWork& work) {
  if (kind_of(work) != JobKind::stability) return Refusal{"stability outcome of a trial job"};
  StabilityOutcome analysis;
  analysis.stability.sampled = from_wire(wire.sampled);
  if (wire.continuous != nullptr) analysis.stability.continuous = from_wire(*wire.continuous);
  analysis.run_seconds = wire.run_seconds;
  return analysis;
}

// The outcome must be of the work's kind.
FromWire<JobOutcome> outcome_from_wire(const bikeofc_msg_JobOutcome& wire, const JobWork& work,
                                       bool ok) {
  switch (wire._d) {
    case bikeofc_msg_JOB_TRIALS:
      return trials_from_wire(wire._u.trials, work, ok);
    case bikeofc_msg_JOB_TRIAL_SUMMARY:
      return blocks_from_wire(wire._u.blocks, work, ok);
    case bikeofc_msg_JOB_STABILITY:
      return stability_from_wire(wire._u.stability, work);
  }
  return Refusal{"unknown job outcome kind " + std::to_string(static_cast<int>(wire._d))};
}

}  // namespace

FromWire<JobResult> WireFormat<JobResult>::from_wire(const Wire& w) {
  if (auto refusal = wrong_version(w.protocol_version)) return *refusal;
  FromWire<JobWork> work = work_from_wire(w.work);
  if (!work) return work.refusal();
  FromWire<JobOutcome> outcome = outcome_from_wire(w.outcome, *work, w.ok);
  if (!outcome) return outcome.refusal();
  JobResult m;
  m.worker_id = from_wire_string(w.worker_id);
  m.worker_name = from_wire_string(w.worker_name);
  m.coordinator_id = from_wire_string(w.coordinator_id);
  m.assignment_id = w.assignment_id;
  m.nonce = w.nonce;
  m.slot = w.slot;
  m.experiment_id = w.experiment_id;
  m.point = w.point;
  m.work = *work;
  m.ok = w.ok;
  m.error = from_wire_string(w.error);
  m.core_version = from_wire_string(w.core_version);
  m.build_flags = from_wire_string(w.build_flags);
  m.outcome = std::move(*outcome);
  return m;
}

}  // namespace bikeofc::protocol::wire
