#pragma once
// The messages of schemas/bikeofc.idl as C++ values. The wire types stay inside the
// protocol library; endpoints.hpp converts on write and validates on take.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial_result.hpp"
#include "bikeofc/core/trial_summary.hpp"

namespace bikeofc::protocol {

/// Must equal PROTOCOL_VERSION of schemas/bikeofc.idl (checked at compile time). Bump both
/// whenever a message changes meaning; receivers drop other versions.
inline constexpr std::int32_t protocol_version = 7;

/// The most trials one job may hold: bounds a JobResult to about 9 MB.
inline constexpr std::int32_t max_job_trials = 100'000;

enum class WorkerState { ready, stopping };

/// What a job computes: trials of its point, or its point's linear stability analysis.
enum class JobKind { trials, stability };

/// Trials [first_trial, first_trial + count) of the job's point; with `summarize` returned as
/// summary blocks (a "store": "summary" experiment: first_trial is then a block start).
struct TrialRange {
  std::int64_t first_trial = 0;
  std::int32_t count = 0;
  bool summarize = false;
  bool operator==(const TrialRange&) const = default;
};

/// The linear stability analysis of the job's point: one analysis, no trials.
struct PointAnalysis {
  bool operator==(const PointAnalysis&) const = default;
};

/// A job's work, of its kind.
using JobWork = std::variant<TrialRange, PointAnalysis>;

inline JobKind kind_of(const JobWork& work) {
  return std::holds_alternative<PointAnalysis>(work) ? JobKind::stability : JobKind::trials;
}

/// The results a job stores: its trials, or its one analysis (what deadlines and progress
/// count).
inline std::int32_t result_count(const JobWork& work) {
  const auto* trials = std::get_if<TrialRange>(&work);
  return trials ? trials->count : 1;
}

/// For logs: "trials 10+5" (trials 10 to 14), or "analysis".
inline std::string to_string(const JobWork& work) {
  const auto* trials = std::get_if<TrialRange>(&work);
  return trials
             ? "trials " + std::to_string(trials->first_trial) + "+" + std::to_string(trials->count)
             : "analysis";
}

/// What one busy slot is doing: its job and how many of the job's trials are finished (0 for
/// an analysis until its result).
struct SlotProgress {
  std::int32_t slot = 0;
  std::uint64_t assignment_id = 0;
  std::int32_t trials_done = 0;
  bool operator==(const SlotProgress&) const = default;
};

/// Worker -> coordinator, keyed by worker_id: "I exist, with these slots and this build".
struct WorkerStatus {
  std::string worker_id;    // unique per process: "<host>-<pid>-<random hex>"
  std::string worker_name;  // "<host>:<pid>", stored with every trial
  std::string core_version;
  std::string build_flags;
  std::int32_t slots = 0;
  WorkerState state = WorkerState::ready;
  std::int64_t trials_executed = 0;
  std::vector<SlotProgress> progress;  // busy slots only
};

/// Coordinator -> worker (in the worker's partition), keyed by (worker_id, slot).
struct JobAssignment {
  std::string worker_id;
  std::int32_t slot = 0;
  std::string coordinator_id;
  std::uint64_t assignment_id = 0;
  std::int64_t experiment_id = 0;
  std::int64_t point = 0;
  std::uint64_t seed = 0;
  JobWork work;
  std::string point_json;
  std::uint64_t nonce = 0;  // random per assignment; only the assigned worker learns it
};

struct TrialOutcome {
  std::int64_t trial = 0;
  core::TrialResult result;
  double run_seconds = 0.0;
};

struct StabilityOutcome {
  core::PointStability stability;
  double run_seconds = 0.0;
};

/// What one job computed: its trials one by one, its analysis, or its trials as summary
/// blocks (core::summarize_trials of them: block starts at multiples of
/// core::kSummaryBlockTrials).
using JobOutcome =
    std::variant<std::vector<TrialOutcome>, StabilityOutcome, std::vector<core::TrialBlockSummary>>;

/// The kind of job that computes `outcome`.
inline JobKind kind_of(const JobOutcome& outcome) {
  return std::holds_alternative<StabilityOutcome>(outcome) ? JobKind::stability : JobKind::trials;
}

/// Worker -> coordinator, keyless: the outcome of one whole job.
struct JobResult {
  std::string worker_id;
  std::string worker_name;
  std::string coordinator_id;
  std::uint64_t assignment_id = 0;
  std::uint64_t nonce = 0;  // echoed from the assignment
  std::int32_t slot = 0;
  std::int64_t experiment_id = 0;
  std::int64_t point = 0;
  JobWork work;  // copied from the assignment
  bool ok = false;
  std::string error;  // the worker's error text when !ok
  std::string core_version;
  std::string build_flags;
  /// When ok, of the work's kind: its trials, first_trial.. in order (as summary blocks when
  /// the range says summarize), or the analysis.
  JobOutcome outcome;
};

enum class RequestKind { submit, cancel, status, workers, resume };

/// Client -> coordinator.
struct Request {
  std::string request_id;
  std::string client;
  RequestKind kind = RequestKind::status;
  // The experiment of cancel and resume. Of a submit: 0, or kSubmitFreshCopies to store
  // every experiment of the spec anew, even one already done (`--new`).
  std::int64_t experiment_id = 0;
  std::string text;
};
inline constexpr std::int64_t kSubmitFreshCopies = 1;

enum class ReplyStatus { ok, invalid, error };

/// Coordinator -> client, keyless; the client keeps the replies with its request_id.
struct Reply {
  std::string request_id;
  std::string coordinator_id;
  ReplyStatus status = ReplyStatus::ok;
  std::string message;
  std::string text;
};

enum class NoticeKind { rejected };

/// Coordinator -> worker, keyless; the worker keeps the notices with its worker_id.
struct WorkerNotice {
  std::string worker_id;
  std::string coordinator_id;
  NoticeKind kind = NoticeKind::rejected;
  std::string message;
};

/// Coordinator -> coordinators and clients, keyed by coordinator_id: "I serve this
/// deployment" (coordinator_presence.hpp), alive as long as the coordinator is.
struct CoordinatorAnnouncement {
  std::string coordinator_id;
  std::string host;
  std::int64_t pid = 0;
  std::string database_path;
  std::string started_at;  // UTC, ISO 8601 with microseconds: orders simultaneous starts
};

}  // namespace bikeofc::protocol
