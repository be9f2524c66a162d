#include "bikeofc/protocol/endpoints.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <variant>

#include "bikeofc.h"  // generated from schemas/bikeofc.idl
#include "bikeofc/protocol/wire_decoding.hpp"
#include "dds/ddsi/ddsi_cdrstream.h"

namespace bikeofc::protocol {

static_assert(protocol_version == bikeofc_msg_PROTOCOL_VERSION,
              "messages.hpp and schemas/bikeofc.idl disagree on the protocol version");

std::string partition_for_worker(const std::string& worker_id) { return "worker/" + worker_id; }

namespace {

// The wire structs point into the message's own strings: dds_write only reads them.
char* wire_string(const std::string& text) { return const_cast<char*>(text.c_str()); }
std::string from_wire_string(const char* text) { return text ? std::string(text) : std::string(); }

bool version_ok(std::int32_t version, std::string& why) {
  if (version == protocol_version) return true;
  why = "protocol version " + std::to_string(version) + ", expected " +
        std::to_string(protocol_version);
  return false;
}

template <class Message>
struct Traits;

template <>
struct Traits<WorkerStatus> {
  using Wire = bikeofc_msg_WorkerStatus;
  static constexpr const char* topic = "bikeofc_worker_status";
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_WorkerStatus_desc; }
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(1); }
  struct Holder {
    Wire wire{};
    std::vector<bikeofc_msg_SlotProgress> progress;
  };
  static void to_wire(const WorkerStatus& m, Holder& h) {
    Wire& w = h.wire;
    w.worker_id = wire_string(m.worker_id);
    w.protocol_version = protocol_version;
    w.worker_name = wire_string(m.worker_name);
    w.core_version = wire_string(m.core_version);
    w.build_flags = wire_string(m.build_flags);
    w.slots = m.slots;
    w.state =
        m.state == WorkerState::ready ? bikeofc_msg_WORKER_READY : bikeofc_msg_WORKER_STOPPING;
    w.trials_executed = m.trials_executed;
    h.progress.resize(m.progress.size());
    for (std::size_t i = 0; i < m.progress.size(); ++i) {
      h.progress[i].slot = m.progress[i].slot;
      h.progress[i].assignment_id = m.progress[i].assignment_id;
      h.progress[i].trials_done = m.progress[i].trials_done;
    }
    w.progress._maximum = w.progress._length = static_cast<std::uint32_t>(h.progress.size());
    w.progress._buffer = h.progress.data();
    w.progress._release = false;
  }
  static std::optional<WorkerStatus> from_wire(const Wire& w, std::string& why) {
    if (!version_ok(w.protocol_version, why)) return std::nullopt;
    WorkerStatus m;
    m.worker_id = from_wire_string(w.worker_id);
    m.worker_name = from_wire_string(w.worker_name);
    m.core_version = from_wire_string(w.core_version);
    m.build_flags = from_wire_string(w.build_flags);
    m.slots = w.slots;
    m.trials_executed = w.trials_executed;
    if (m.worker_id.empty())
      why = "empty worker_id";
    else if (w.slots < 0 || w.slots > 4096)
      why = "slots = " + std::to_string(w.slots) + ": must be in [0, 4096]";
    else if (w.state != bikeofc_msg_WORKER_READY && w.state != bikeofc_msg_WORKER_STOPPING)
      why = "bad state";
    else if (w.progress._length > static_cast<std::uint32_t>(w.slots))
      why = "more progress entries than slots";
    if (!why.empty()) return std::nullopt;
    for (std::uint32_t i = 0; i < w.progress._length; ++i) {
      const bikeofc_msg_SlotProgress& p = w.progress._buffer[i];
      if (p.slot < 0 || p.slot >= w.slots || p.trials_done < 0) {
        why = "slot progress out of range (slot " + std::to_string(p.slot) + ", trials_done " +
              std::to_string(p.trials_done) + ")";
        return std::nullopt;
      }
      m.progress.push_back({p.slot, p.assignment_id, p.trials_done});
    }
    m.state = w.state == bikeofc_msg_WORKER_READY ? WorkerState::ready : WorkerState::stopping;
    return m;
  }
};

// A job's work: only a trial job carries a member (its range); a stability job is the
// discriminator alone.
void to_wire(const JobWork& work, bikeofc_msg_JobWork& wire) {
  if (const auto* trials = std::get_if<TrialRange>(&work)) {
    wire._d = bikeofc_msg_JOB_TRIALS;
    wire._u.trials.first_trial = trials->first_trial;
    wire._u.trials.count = trials->count;
    wire._u.trials.summarize = trials->summarize;
  } else {
    wire._d = bikeofc_msg_JOB_STABILITY;
  }
}

std::optional<JobWork> from_wire(const bikeofc_msg_JobWork& wire, std::string& why) {
  switch (wire._d) {
    case bikeofc_msg_JOB_TRIALS: {
      const bikeofc_msg_TrialRange& trials = wire._u.trials;
      if (trials.first_trial < 0) {
        why = "first_trial = " + std::to_string(trials.first_trial) + ": must be >= 0";
        return std::nullopt;
      }
      if (trials.count <= 0 || trials.count > max_job_trials) {
        why = "count = " + std::to_string(trials.count) + ": must be in [1, " +
              std::to_string(max_job_trials) + "]";
        return std::nullopt;
      }
      if (trials.summarize && core::block_start(trials.first_trial) != trials.first_trial) {
        why = "first_trial = " + std::to_string(trials.first_trial) +
              ": a summarized range starts at a multiple of " +
              std::to_string(core::kSummaryBlockTrials);
        return std::nullopt;
      }
      return TrialRange{trials.first_trial, trials.count, trials.summarize};
    }
    case bikeofc_msg_JOB_STABILITY:
      return PointAnalysis{};
    case bikeofc_msg_JOB_TRIAL_SUMMARY:
      break;  // an outcome's kind, not a work's: a summarized range is JOB_TRIALS
  }
  why = "unknown job kind " + std::to_string(static_cast<int>(wire._d));
  return std::nullopt;
}

template <>
struct Traits<JobAssignment> {
  using Wire = bikeofc_msg_JobAssignment;
  static constexpr const char* topic = "bikeofc_job";
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_JobAssignment_desc; }
  // Keep-last 1 per (worker, slot) loses nothing: a slot's next job is written only after
  // the previous job's result arrived. Transient-local covers a reader not yet matched.
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(1); }
  static Wire to_wire(const JobAssignment& m) {
    Wire w{};
    w.worker_id = wire_string(m.worker_id);
    w.slot = m.slot;
    w.protocol_version = protocol_version;
    w.coordinator_id = wire_string(m.coordinator_id);
    w.assignment_id = m.assignment_id;
    w.experiment_id = m.experiment_id;
    w.point = m.point;
    w.seed = m.seed;
    protocol::to_wire(m.work, w.work);
    w.point_json = wire_string(m.point_json);
    w.nonce = m.nonce;
    return w;
  }
  static std::optional<JobAssignment> from_wire(const Wire& w, std::string& why) {
    if (!version_ok(w.protocol_version, why)) return std::nullopt;
    JobAssignment m;
    m.worker_id = from_wire_string(w.worker_id);
    m.slot = w.slot;
    m.coordinator_id = from_wire_string(w.coordinator_id);
    m.assignment_id = w.assignment_id;
    m.experiment_id = w.experiment_id;
    m.point = w.point;
    m.seed = w.seed;
    m.point_json = from_wire_string(w.point_json);
    m.nonce = w.nonce;
    if (w.slot < 0) {
      why = "slot = " + std::to_string(w.slot) + ": must be >= 0";
      return std::nullopt;
    }
    if (w.point < 0) {
      why = "point = " + std::to_string(w.point) + ": must be >= 0";
      return std::nullopt;
    }
    auto work = protocol::from_wire(w.work, why);
    if (!work) return std::nullopt;
    m.work = *work;
    return m;
  }
};

// The result records member by member, from core's field lists: each wire struct has a
// member of each core member's name (schemas/bikeofc.idl), and the counts are checked here,
// so that a field missing on either side does not compile.
static_assert(core::member_count<bikeofc_msg_TrialOutcome>() ==
                  core::field_count<core::TrialResult> + 2,
              "TrialOutcome: trial, the fields of core::TrialResult, run_seconds");
static_assert(core::member_count<bikeofc_msg_MeasureMoments>() ==
                  core::member_count<core::MeasureMoments>(),
              "MeasureMoments: the members of core::MeasureMoments");
static_assert(core::member_count<bikeofc_msg_TrialBlockSummary>() ==
                  core::member_count<core::TrialBlockSummary>(),
              "TrialBlockSummary: the members of core::TrialBlockSummary");
static_assert(core::member_count<bikeofc_msg_SampledStability>() ==
                  core::field_count<core::DiscreteStability>,
              "SampledStability: the fields of core::DiscreteStability");
static_assert(core::member_count<bikeofc_msg_ContinuousStability>() ==
                  core::field_count<core::ContinuousStability>,
              "ContinuousStability: the fields of core::ContinuousStability");

// An absent value is a null pointer on the wire; a present one points into the message,
// which outlives the write (dds_write only reads it).
template <class Value>
void to_wire_value(const Value& value, Value& wire) {
  wire = value;
}
inline void to_wire_value(const std::optional<double>& value, double*& wire) {
  wire = value ? const_cast<double*>(&*value) : nullptr;
}
template <class Value, class Wire>
void from_wire_value(const Wire& wire, Value& value) {
  value = wire;
}
inline void from_wire_value(double* const& wire, std::optional<double>& value) {
  value = wire ? std::optional<double>(*wire) : std::nullopt;
}

#define BIKEOFC_TO_WIRE(member, name, unit, help) to_wire_value(record.member, wire.member);
#define BIKEOFC_FROM_WIRE(member, name, unit, help) from_wire_value(wire.member, record.member);

void to_wire(const core::TrialResult& record, bikeofc_msg_TrialOutcome& wire) {
  BIKEOFC_TRIAL_RESULT_FIELDS(BIKEOFC_TO_WIRE)
}
void from_wire(const bikeofc_msg_TrialOutcome& wire, core::TrialResult& record) {
  BIKEOFC_TRIAL_RESULT_FIELDS(BIKEOFC_FROM_WIRE)
}
void to_wire(const core::DiscreteStability& record, bikeofc_msg_SampledStability& wire) {
  BIKEOFC_SAMPLED_STABILITY_FIELDS(BIKEOFC_TO_WIRE)
}
void from_wire(const bikeofc_msg_SampledStability& wire, core::DiscreteStability& record) {
  BIKEOFC_SAMPLED_STABILITY_FIELDS(BIKEOFC_FROM_WIRE)
}
void to_wire(const core::ContinuousStability& record, bikeofc_msg_ContinuousStability& wire) {
  BIKEOFC_CONTINUOUS_STABILITY_FIELDS(BIKEOFC_TO_WIRE)
}
void from_wire(const bikeofc_msg_ContinuousStability& wire, core::ContinuousStability& record) {
  BIKEOFC_CONTINUOUS_STABILITY_FIELDS(BIKEOFC_FROM_WIRE)
}

#undef BIKEOFC_TO_WIRE
#undef BIKEOFC_FROM_WIRE

void to_wire(const core::MeasureMoments& m, bikeofc_msg_MeasureMoments& wire) {
  wire = {m.count, m.mean, m.m2, m.min, m.max};
}
core::MeasureMoments from_wire(const bikeofc_msg_MeasureMoments& wire) {
  return {wire.count, wire.mean, wire.m2, wire.min, wire.max};
}

#define BIKEOFC_MEASURE_TO_WIRE(member, set) to_wire(block.member, wire.member);
#define BIKEOFC_MEASURE_FROM_WIRE(member, set) block.member = from_wire(wire.member);

void to_wire(const core::TrialBlockSummary& block, bikeofc_msg_TrialBlockSummary& wire) {
  wire.first_trial = block.first_trial;
  wire.trials = block.trials;
  wire.skids = block.skids;
  wire.falls = block.falls;
  wire.skid_bits = block.skid_bits;
  wire.fell_bits = block.fell_bits;
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_MEASURE_TO_WIRE)
  wire.run_seconds = block.run_seconds;
}
core::TrialBlockSummary from_wire(const bikeofc_msg_TrialBlockSummary& wire) {
  core::TrialBlockSummary block;
  block.first_trial = wire.first_trial;
  block.trials = wire.trials;
  block.skids = wire.skids;
  block.falls = wire.falls;
  block.skid_bits = wire.skid_bits;
  block.fell_bits = wire.fell_bits;
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_MEASURE_FROM_WIRE)
  block.run_seconds = wire.run_seconds;
  return block;
}

#undef BIKEOFC_MEASURE_TO_WIRE
#undef BIKEOFC_MEASURE_FROM_WIRE

// Why `blocks` are not the summary of the trials `range` names: they must tile it in order,
// each within one block of core::kSummaryBlockTrials trials and starting at its start (or at
// the range's), with bitmaps and counts that agree. The values' plausibility is the
// coordinator's (coordinator/result_checks.hpp), which knows the point.
std::optional<std::string> misshapen_blocks(const std::vector<core::TrialBlockSummary>& blocks,
                                            const TrialRange& range) {
  std::int64_t next = range.first_trial;
  const std::int64_t end = range.first_trial + range.count;
  for (const core::TrialBlockSummary& block : blocks) {
    const std::int64_t block_end =
        std::min(core::block_start(next) + core::kSummaryBlockTrials, end);
    if (block.first_trial != next || block.trials != block_end - next) {
      return "block at trial " + std::to_string(block.first_trial) + " of " +
             std::to_string(block.trials) + " trials: expected " + std::to_string(next) + " of " +
             std::to_string(block_end - next);
    }
    const std::uint64_t within =
        block.trials == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << block.trials) - 1;
    if ((block.skid_bits & ~within) != 0 || (block.fell_bits & ~block.skid_bits) != 0 ||
        std::popcount(block.skid_bits) != block.skids ||
        std::popcount(block.fell_bits) != block.falls) {
      return "block at trial " + std::to_string(block.first_trial) +
             ": skids, falls and their bitmaps disagree (falls must be skids, bits within its " +
             std::to_string(block.trials) + " trials)";
    }
    next = block_end;
  }
  if (next != end) {
    return "blocks end at trial " + std::to_string(next) + ", the range at " + std::to_string(end);
  }
  return std::nullopt;
}

template <>
struct Traits<JobResult> {
  using Wire = bikeofc_msg_JobResult;
  static constexpr const char* topic = "bikeofc_job_result";
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_JobResult_desc; }
  static void qos(Qos& qos) { qos.reliable(DDS_SECS(1)).volatile_durability().keep_all(); }
  struct Holder {
    Wire wire{};
    std::vector<bikeofc_msg_TrialOutcome> outcomes;
    std::vector<bikeofc_msg_TrialBlockSummary> blocks;
    bikeofc_msg_ContinuousStability continuous{};
  };
  static void to_wire(const JobResult& m, Holder& h) {
    Wire& w = h.wire;
    w.protocol_version = protocol_version;
    w.worker_id = wire_string(m.worker_id);
    w.worker_name = wire_string(m.worker_name);
    w.coordinator_id = wire_string(m.coordinator_id);
    w.assignment_id = m.assignment_id;
    w.nonce = m.nonce;
    w.slot = m.slot;
    w.experiment_id = m.experiment_id;
    w.point = m.point;
    protocol::to_wire(m.work, w.work);
    w.ok = m.ok;
    w.error = wire_string(m.error);
    w.core_version = wire_string(m.core_version);
    w.build_flags = wire_string(m.build_flags);
    if (const auto* trials = std::get_if<std::vector<TrialOutcome>>(&m.outcome)) {
      w.outcome._d = bikeofc_msg_JOB_TRIALS;
      h.outcomes.resize(trials->size());
      for (std::size_t i = 0; i < trials->size(); ++i) {
        const TrialOutcome& t = (*trials)[i];
        bikeofc_msg_TrialOutcome& o = h.outcomes[i];
        o.trial = t.trial;
        protocol::to_wire(t.result, o);
        o.run_seconds = t.run_seconds;
      }
      auto& sequence = w.outcome._u.trials;
      sequence._maximum = sequence._length = static_cast<std::uint32_t>(h.outcomes.size());
      sequence._buffer = h.outcomes.data();
      sequence._release = false;
    } else if (const auto* blocks = std::get_if<std::vector<core::TrialBlockSummary>>(&m.outcome)) {
      w.outcome._d = bikeofc_msg_JOB_TRIAL_SUMMARY;
      h.blocks.resize(blocks->size());
      for (std::size_t i = 0; i < blocks->size(); ++i) protocol::to_wire((*blocks)[i], h.blocks[i]);
      auto& sequence = w.outcome._u.blocks;
      sequence._maximum = sequence._length = static_cast<std::uint32_t>(h.blocks.size());
      sequence._buffer = h.blocks.data();
      sequence._release = false;
    } else {
      const StabilityOutcome& a = std::get<StabilityOutcome>(m.outcome);
      w.outcome._d = bikeofc_msg_JOB_STABILITY;
      bikeofc_msg_StabilityOutcome& o = w.outcome._u.stability;
      protocol::to_wire(a.stability.sampled, o.sampled);
      o.continuous = nullptr;
      if (a.stability.continuous) {
        protocol::to_wire(*a.stability.continuous, h.continuous);
        o.continuous = &h.continuous;
      }
      o.run_seconds = a.run_seconds;
    }
  }
  static std::optional<JobResult> from_wire(const Wire& w, std::string& why) {
    if (!version_ok(w.protocol_version, why)) return std::nullopt;
    JobResult m;
    m.worker_id = from_wire_string(w.worker_id);
    m.worker_name = from_wire_string(w.worker_name);
    m.coordinator_id = from_wire_string(w.coordinator_id);
    m.assignment_id = w.assignment_id;
    m.nonce = w.nonce;
    m.slot = w.slot;
    m.experiment_id = w.experiment_id;
    m.point = w.point;
    auto work = protocol::from_wire(w.work, why);
    if (!work) return std::nullopt;
    m.work = *work;
    m.ok = w.ok;
    m.error = from_wire_string(w.error);
    m.core_version = from_wire_string(w.core_version);
    m.build_flags = from_wire_string(w.build_flags);
    switch (w.outcome._d) {
      case bikeofc_msg_JOB_TRIALS: {
        // An ok result holds its work's trials, in order from first_trial; an analysis has
        // none (a failed one is sent as no trials, of either kind).
        const auto& sequence = w.outcome._u.trials;
        const auto* range = std::get_if<TrialRange>(&m.work);
        if (m.ok && range != nullptr && range->summarize) {
          why = "ok result with trials for a summarized range (it returns summary blocks)";
          return std::nullopt;
        }
        if ((range == nullptr && sequence._length > 0) ||
            (m.ok &&
             (range == nullptr || sequence._length != static_cast<std::uint32_t>(range->count)))) {
          why = std::string(m.ok ? "ok" : "failed") + " result with " +
                std::to_string(sequence._length) + " trials for " +
                (range ? "count " + std::to_string(range->count) : std::string("an analysis"));
          return std::nullopt;
        }
        std::vector<TrialOutcome> trials;
        trials.reserve(sequence._length);
        for (std::uint32_t i = 0; i < sequence._length; ++i) {
          const bikeofc_msg_TrialOutcome& o = sequence._buffer[i];
          TrialOutcome t;
          t.trial = o.trial;
          protocol::from_wire(o, t.result);
          t.run_seconds = o.run_seconds;
          if (t.trial != range->first_trial + i) {
            why = "trial " + std::to_string(t.trial) + " out of order (expected " +
                  std::to_string(range->first_trial + i) + ")";
            return std::nullopt;
          }
          trials.push_back(t);
        }
        m.outcome = std::move(trials);
        break;
      }
      case bikeofc_msg_JOB_TRIAL_SUMMARY: {
        const auto* range = std::get_if<TrialRange>(&m.work);
        if (!m.ok || range == nullptr || !range->summarize) {
          why = "summary blocks for a job that is not a summarized trial range (or failed)";
          return std::nullopt;
        }
        const auto& sequence = w.outcome._u.blocks;
        // At most one block per trial: a bound before anything is allocated.
        if (sequence._length > static_cast<std::uint32_t>(range->count)) {
          why = std::to_string(sequence._length) + " blocks for " + std::to_string(range->count) +
                " trials";
          return std::nullopt;
        }
        std::vector<core::TrialBlockSummary> blocks;
        blocks.reserve(sequence._length);
        for (std::uint32_t i = 0; i < sequence._length; ++i)
          blocks.push_back(protocol::from_wire(sequence._buffer[i]));
        if (auto problem = misshapen_blocks(blocks, *range)) {
          why = *problem;
          return std::nullopt;
        }
        m.outcome = std::move(blocks);
        break;
      }
      case bikeofc_msg_JOB_STABILITY: {
        if (kind_of(m.work) != JobKind::stability) {
          why = "stability outcome of a trial job";
          return std::nullopt;
        }
        const bikeofc_msg_StabilityOutcome& o = w.outcome._u.stability;
        StabilityOutcome a;
        protocol::from_wire(o.sampled, a.stability.sampled);
        if (o.continuous != nullptr) {
          core::ContinuousStability continuous;
          protocol::from_wire(*o.continuous, continuous);
          a.stability.continuous = continuous;
        }
        a.run_seconds = o.run_seconds;
        m.outcome = a;
        break;
      }
      default:
        why = "unknown job outcome kind " + std::to_string(static_cast<int>(w.outcome._d));
        return std::nullopt;
    }
    return m;
  }
};

template <>
struct Traits<Request> {
  using Wire = bikeofc_msg_Request;
  static constexpr const char* topic = "bikeofc_request";
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_Request_desc; }
  static void qos(Qos& qos) { qos.reliable().volatile_durability().keep_all(); }
  static Wire to_wire(const Request& m) {
    Wire w{};
    w.protocol_version = protocol_version;
    w.request_id = wire_string(m.request_id);
    w.client = wire_string(m.client);
    switch (m.kind) {
      case RequestKind::submit:
        w.kind = bikeofc_msg_REQUEST_SUBMIT;
        break;
      case RequestKind::cancel:
        w.kind = bikeofc_msg_REQUEST_CANCEL;
        break;
      case RequestKind::status:
        w.kind = bikeofc_msg_REQUEST_STATUS;
        break;
      case RequestKind::workers:
        w.kind = bikeofc_msg_REQUEST_WORKERS;
        break;
      case RequestKind::resume:
        w.kind = bikeofc_msg_REQUEST_RESUME;
        break;
    }
    w.experiment_id = m.experiment_id;
    w.text = wire_string(m.text);
    return w;
  }
  static std::optional<Request> from_wire(const Wire& w, std::string& why) {
    if (!version_ok(w.protocol_version, why)) return std::nullopt;
    Request m;
    m.request_id = from_wire_string(w.request_id);
    m.client = from_wire_string(w.client);
    m.experiment_id = w.experiment_id;
    m.text = from_wire_string(w.text);
    switch (w.kind) {
      case bikeofc_msg_REQUEST_SUBMIT:
        m.kind = RequestKind::submit;
        break;
      case bikeofc_msg_REQUEST_CANCEL:
        m.kind = RequestKind::cancel;
        break;
      case bikeofc_msg_REQUEST_STATUS:
        m.kind = RequestKind::status;
        break;
      case bikeofc_msg_REQUEST_WORKERS:
        m.kind = RequestKind::workers;
        break;
      case bikeofc_msg_REQUEST_RESUME:
        m.kind = RequestKind::resume;
        break;
      default:
        why = "unknown request kind " + std::to_string(static_cast<int>(w.kind));
        return std::nullopt;
    }
    if (m.request_id.empty()) {
      why = "empty request_id";
      return std::nullopt;
    }
    return m;
  }
};

template <>
struct Traits<Reply> {
  using Wire = bikeofc_msg_Reply;
  static constexpr const char* topic = "bikeofc_reply";
  // Transient-local with a short history: a client whose reader matched a moment after
  // the coordinator replied still gets its reply.
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(32); }
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_Reply_desc; }
  static Wire to_wire(const Reply& m) {
    Wire w{};
    w.protocol_version = protocol_version;
    w.request_id = wire_string(m.request_id);
    w.coordinator_id = wire_string(m.coordinator_id);
    w.status = m.status == ReplyStatus::ok        ? bikeofc_msg_REPLY_OK
               : m.status == ReplyStatus::invalid ? bikeofc_msg_REPLY_INVALID
                                                  : bikeofc_msg_REPLY_ERROR;
    w.message = wire_string(m.message);
    w.text = wire_string(m.text);
    return w;
  }
  static std::optional<Reply> from_wire(const Wire& w, std::string& why) {
    if (!version_ok(w.protocol_version, why)) return std::nullopt;
    Reply m;
    m.request_id = from_wire_string(w.request_id);
    m.coordinator_id = from_wire_string(w.coordinator_id);
    m.message = from_wire_string(w.message);
    m.text = from_wire_string(w.text);
    switch (w.status) {
      case bikeofc_msg_REPLY_OK:
        m.status = ReplyStatus::ok;
        break;
      case bikeofc_msg_REPLY_INVALID:
        m.status = ReplyStatus::invalid;
        break;
      case bikeofc_msg_REPLY_ERROR:
        m.status = ReplyStatus::error;
        break;
      default:
        why = "unknown reply status";
        return std::nullopt;
    }
    return m;
  }
};

template <>
struct Traits<WorkerNotice> {
  using Wire = bikeofc_msg_WorkerNotice;
  static constexpr const char* topic = "bikeofc_worker_notice";
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(32); }
  static const dds_topic_descriptor_t* descriptor() { return &bikeofc_msg_WorkerNotice_desc; }
  static Wire to_wire(const WorkerNotice& m) {
    Wire w{};
    w.protocol_version = protocol_version;
    w.worker_id = wire_string(m.worker_id);
    w.coordinator_id = wire_string(m.coordinator_id);
    w.kind = bikeofc_msg_NOTICE_REJECTED;
    w.message = wire_string(m.message);
    return w;
  }
  static std::optional<WorkerNotice> from_wire(const Wire& w, std::string& why) {
    if (!version_ok(w.protocol_version, why)) return std::nullopt;
    if (w.kind != bikeofc_msg_NOTICE_REJECTED) {
      why = "unknown notice kind";
      return std::nullopt;
    }
    WorkerNotice m;
    m.worker_id = from_wire_string(w.worker_id);
    m.coordinator_id = from_wire_string(w.coordinator_id);
    m.kind = NoticeKind::rejected;
    m.message = from_wire_string(w.message);
    return m;
  }
};

template <>
struct Traits<CoordinatorAnnouncement> {
  using Wire = bikeofc_msg_CoordinatorAnnouncement;
  static constexpr const char* topic = "bikeofc_coordinator";
  static const dds_topic_descriptor_t* descriptor() {
    return &bikeofc_msg_CoordinatorAnnouncement_desc;
  }
  // Transient-local: a coordinator or client that starts later still hears of every live
  // coordinator; the instance ends with its writer (the participant's lease).
  static void qos(Qos& qos) { qos.reliable().transient_local().keep_last(1); }
  static Wire to_wire(const CoordinatorAnnouncement& m) {
    Wire w{};
    w.coordinator_id = wire_string(m.coordinator_id);
    w.protocol_version = protocol_version;
    w.host = wire_string(m.host);
    w.pid = m.pid;
    w.database_path = wire_string(m.database_path);
    w.started_at = wire_string(m.started_at);
    return w;
  }
  static std::optional<CoordinatorAnnouncement> from_wire(const Wire& w, std::string& why) {
    if (!version_ok(w.protocol_version, why)) return std::nullopt;
    CoordinatorAnnouncement m;
    m.coordinator_id = from_wire_string(w.coordinator_id);
    m.host = from_wire_string(w.host);
    m.pid = w.pid;
    m.database_path = from_wire_string(w.database_path);
    m.started_at = from_wire_string(w.started_at);
    if (m.coordinator_id.empty()) {
      why = "empty coordinator_id";
      return std::nullopt;
    }
    return m;
  }
};

// Writing: messages with sequences need storage for them (a Holder); the others convert
// in place.
template <class Message>
dds_return_t write_message(dds_entity_t writer, const Message& message, bool unregister) {
  if constexpr (requires { typename Traits<Message>::Holder; }) {
    typename Traits<Message>::Holder holder;
    Traits<Message>::to_wire(message, holder);
    return unregister ? dds_unregister_instance(writer, &holder.wire)
                      : dds_write(writer, &holder.wire);
  } else {
    const auto wire = Traits<Message>::to_wire(message);
    return unregister ? dds_unregister_instance(writer, &wire) : dds_write(writer, &wire);
  }
}

Entity create_topic(const Participant& participant, const dds_topic_descriptor_t* descriptor,
                    const char* name) {
  return Entity(
      check_dds(dds_create_topic(participant.handle(), descriptor, name, nullptr, nullptr),
                "dds_create_topic"));
}

// The parent of a writer or reader: a publisher or subscriber in the deployment's
// partition, or in `partition` within it (DDS sets partitions on those, not on the
// endpoints), kept alive in `holder`. Nothing is in DDS's default partition.
dds_entity_t partition_parent(const Participant& participant, const std::string& partition,
                              dds_entity_t (*create)(dds_entity_t, const dds_qos_t*,
                                                     const dds_listener_t*),
                              const char* what, Entity& holder) {
  Qos qos;
  qos.partition(participant.deployment().partition(partition));
  holder = Entity(check_dds(create(participant.handle(), qos.get(), nullptr), what));
  return holder.handle();
}

}  // namespace

template <class Message>
Writer<Message>::Writer(const Participant& participant, const std::string& partition)
    : topic_(create_topic(participant, Traits<Message>::descriptor(), Traits<Message>::topic)) {
  const dds_entity_t parent = partition_parent(participant, partition, dds_create_publisher,
                                               "dds_create_publisher", publisher_);
  Qos qos;
  Traits<Message>::qos(qos);
  entity_ = Entity(check_dds(dds_create_writer(parent, topic_.handle(), qos.get(), nullptr),
                             "dds_create_writer"));
}

template <class Message>
void Writer<Message>::write(const Message& message) const {
  check_dds(write_message(entity_.handle(), message, false), Traits<Message>::topic);
}

template <class Message>
void Writer<Message>::unregister(const Message& message) const {
  // An instance never written cannot be unregistered; that is not an error here.
  (void)write_message(entity_.handle(), message, true);
}

template <class Message>
std::int32_t Writer<Message>::matched_readers() const {
  dds_publication_matched_status_t status{};
  check_dds(dds_get_publication_matched_status(entity_.handle(), &status),
            "dds_get_publication_matched_status");
  return static_cast<std::int32_t>(status.current_count);
}

template <class Message>
Reader<Message>::Reader(const Participant& participant, const std::string& partition)
    : topic_(create_topic(participant, Traits<Message>::descriptor(), Traits<Message>::topic)) {
  const dds_entity_t parent = partition_parent(participant, partition, dds_create_subscriber,
                                               "dds_create_subscriber", subscriber_);
  Qos qos;
  Traits<Message>::qos(qos);
  entity_ = Entity(check_dds(dds_create_reader(parent, topic_.handle(), qos.get(), nullptr),
                             "dds_create_reader"));
}

template <class Message>
std::vector<Received<Message>> Reader<Message>::take(std::size_t max_samples) const {
  using Wire = typename Traits<Message>::Wire;
  constexpr std::size_t batch = 64;
  std::vector<Received<Message>> received;
  while (received.size() < max_samples) {
    std::array<void*, batch> samples{};  // null: Cyclone lends its buffers
    std::array<dds_sample_info_t, batch> infos{};
    const std::size_t want = std::min(batch, max_samples - received.size());
    const dds_return_t count =
        dds_take(entity_.handle(), samples.data(), infos.data(), want, static_cast<uint32_t>(want));
    if (count <= 0) break;
    for (dds_return_t i = 0; i < count; ++i) {
      Received<Message> r;
      r.instance = infos[i].instance_handle;
      r.alive = infos[i].instance_state == DDS_IST_ALIVE;
      r.sender = sender_of(infos[i].publication_handle);
      if (infos[i].valid_data) {
        r.message = Traits<Message>::from_wire(*static_cast<const Wire*>(samples[i]), r.malformed);
        if (!r.message && r.malformed.empty()) r.malformed = "invalid message";
      }
      received.push_back(std::move(r));
    }
    dds_return_loan(entity_.handle(), samples.data(), count);
    if (static_cast<std::size_t>(count) < want) break;
  }
  return received;
}

template <class Message>
std::uint64_t Reader<Message>::sender_of(dds_instance_handle_t publication) const {
  if (publication == 0) return 0;
  if (auto known = senders_.find(publication); known != senders_.end()) return known->second;
  dds_builtintopic_endpoint_t* endpoint =
      dds_get_matched_publication_data(entity_.handle(), publication);
  if (endpoint == nullptr) return 0;  // the writer is already gone: unknown, never trusted
  const std::uint64_t participant = endpoint->participant_instance_handle;
  dds_builtintopic_free_endpoint(endpoint);
  if (senders_.size() > 4096) senders_.clear();  // writers come and go; stay bounded
  senders_[publication] = participant;
  return participant;
}

template <class Message>
std::int32_t Reader<Message>::matched_writers() const {
  dds_subscription_matched_status_t status{};
  check_dds(dds_get_subscription_matched_status(entity_.handle(), &status),
            "dds_get_subscription_matched_status");
  return static_cast<std::int32_t>(status.current_count);
}

template <class Message>
std::set<std::uint64_t> Reader<Message>::matched_participants() const {
  std::vector<dds_instance_handle_t> publications(64);
  for (;;) {
    const dds_return_t count = check_dds(
        dds_get_matched_publications(entity_.handle(), publications.data(), publications.size()),
        "dds_get_matched_publications");
    const auto matched = static_cast<std::size_t>(count);
    if (matched <= publications.size()) {
      publications.resize(matched);
      break;
    }
    publications.resize(matched);  // more writers than room: ask again
  }
  std::set<std::uint64_t> participants;
  for (const dds_instance_handle_t publication : publications) {
    if (const std::uint64_t participant = sender_of(publication); participant != 0)
      participants.insert(participant);
  }
  return participants;
}

namespace {

template <class Message>
Decoded decode_as(std::span<const std::uint8_t> bytes) {
  using Wire = typename Traits<Message>::Wire;
  const dds_topic_descriptor_t* descriptor = Traits<Message>::descriptor();
  Decoded decoded;
  // Nothing to decode in no bytes (and Cyclone's normalizer must not see a null buffer).
  if (bytes.empty() || bytes.size() > (1u << 24)) return decoded;
  // Normalization rewrites in place and reads aligned words: an aligned copy.
  std::vector<std::uint64_t> data((bytes.size() + 7) / 8);
  std::memcpy(data.data(), bytes.data(), bytes.size());
  const auto size = static_cast<std::uint32_t>(bytes.size());
  const std::uint32_t xcdr = dds_stream_minimum_xcdr_version(descriptor->m_ops);
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(reinterpret_cast<char*>(data.data()), &offset, size, false, xcdr,
                                descriptor->m_ops) == nullptr)
    return decoded;
  std::vector<std::uint64_t> sample((descriptor->m_size + 7) / 8 + 1, 0);
  dds_istream_t stream;
  dds_istream_init(&stream, size, data.data(), xcdr);
  dds_stream_read(&stream, reinterpret_cast<char*>(sample.data()), descriptor->m_ops);
  dds_istream_fini(&stream);
  decoded.deserialized = true;
  const auto message =
      Traits<Message>::from_wire(*reinterpret_cast<const Wire*>(sample.data()), decoded.why);
  decoded.valid = message.has_value();
  if (decoded.valid != decoded.why.empty()) std::abort();  // a verdict without its reason
  dds_stream_free_sample(sample.data(), descriptor->m_ops);
  return decoded;
}

template <class Message>
std::vector<std::uint8_t> serialize(const Message& message) {
  const dds_topic_descriptor_t* descriptor = Traits<Message>::descriptor();
  dds_ostream_t stream;
  const std::uint32_t xcdr = dds_stream_minimum_xcdr_version(descriptor->m_ops);
  dds_ostream_init(&stream, 0, xcdr);
  const auto write = [&](const auto& wire) {
    (void)dds_stream_write(&stream, reinterpret_cast<const char*>(&wire), descriptor->m_ops);
  };
  if constexpr (requires { typename Traits<Message>::Holder; }) {
    typename Traits<Message>::Holder holder;
    Traits<Message>::to_wire(message, holder);
    write(holder.wire);
  } else {
    write(Traits<Message>::to_wire(message));
  }
  std::vector<std::uint8_t> bytes(stream.m_buffer, stream.m_buffer + stream.m_index);
  dds_ostream_fini(&stream);
  return bytes;
}

}  // namespace

std::vector<std::uint8_t> example_serialized(WireTopic topic) {
  switch (topic) {
    case WireTopic::worker_status:
      return serialize(WorkerStatus{
          "host-1-ab", "host:1", "0.2.0+x", "gcc", 2, WorkerState::ready, 10, {{0, 7, 3}}});
    case WireTopic::job: {
      JobAssignment job;
      job.worker_id = "host-1-ab";
      job.coordinator_id = "coordinator-host-2-cd";
      job.assignment_id = 7;
      job.work = TrialRange{0, 2};
      job.point_json = R"({"model":"sdp"})";
      job.nonce = 99;
      return serialize(job);
    }
    case WireTopic::job_result: {
      JobResult result;
      result.worker_id = "host-1-ab";
      result.coordinator_id = "coordinator-host-2-cd";
      result.assignment_id = 7;
      result.work = TrialRange{0, 2};
      result.ok = true;
      result.outcome = std::vector<TrialOutcome>{{0, {}, 0.1}, {1, {}, 0.1}};
      return serialize(result);
    }
    case WireTopic::request:
      return serialize(Request{"r1", "client", RequestKind::status, 0, ""});
    case WireTopic::reply:
      return serialize(Reply{"r1", "coordinator-host-2-cd", ReplyStatus::ok, "", "{}"});
    case WireTopic::worker_notice:
      return serialize(WorkerNotice{"host-1-ab", "coordinator-host-2-cd", NoticeKind::rejected,
                                    "another core version"});
    case WireTopic::coordinator:
      return serialize(CoordinatorAnnouncement{"coordinator-host-2-cd", "host", 2, "/x.db",
                                               "2026-12-24T18:00:00.000000Z"});
  }
  return {};
}

Decoded decode_serialized(WireTopic topic, std::span<const std::uint8_t> bytes) {
  switch (topic) {
    case WireTopic::worker_status:
      return decode_as<WorkerStatus>(bytes);
    case WireTopic::job:
      return decode_as<JobAssignment>(bytes);
    case WireTopic::job_result:
      return decode_as<JobResult>(bytes);
    case WireTopic::request:
      return decode_as<Request>(bytes);
    case WireTopic::reply:
      return decode_as<Reply>(bytes);
    case WireTopic::worker_notice:
      return decode_as<WorkerNotice>(bytes);
    case WireTopic::coordinator:
      return decode_as<CoordinatorAnnouncement>(bytes);
  }
  return {};
}

template class Writer<WorkerStatus>;
template class Writer<JobAssignment>;
template class Writer<JobResult>;
template class Writer<Request>;
template class Writer<Reply>;
template class Writer<WorkerNotice>;
template class Writer<CoordinatorAnnouncement>;
template class Reader<WorkerStatus>;
template class Reader<JobAssignment>;
template class Reader<JobResult>;
template class Reader<Request>;
template class Reader<Reply>;
template class Reader<WorkerNotice>;
template class Reader<CoordinatorAnnouncement>;

}  // namespace bikeofc::protocol
