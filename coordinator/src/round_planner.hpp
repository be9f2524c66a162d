#pragma once
// Planning adaptive experiments' rounds off the coordinator's main thread: building a
// threshold experiment's posteriors and placing a round on each of thousands of thresholds
// takes seconds, during which the coordinator must go on answering status, assigning other
// experiments' jobs and storing results. One thread and its own database connection, as
// ExperimentIntake; the main loop hands it an experiment's rounds (or none yet: they are
// built here from the spec) and collects them back with the next round's jobs.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bikeofc/coordinator/adaptive_rounds.hpp"
#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::coordinator {

class RoundPlanner {
 public:
  struct Planned {
    std::int64_t experiment_id = 0;
    std::unique_ptr<AdaptiveRounds> rounds;  // back to its experiment (null if building failed)
    std::vector<Job> jobs;                   // of the current rounds, not stored yet
    std::optional<std::string> error;        // planning failed: the experiment fails with it
  };

  /// `testing_crash`: for tests only, the process kills itself (SIGKILL, as the kernel's
  /// out-of-memory killer would) when it starts planning.
  explicit RoundPlanner(std::string database_path, bool testing_crash = false);
  /// Finishes the planning under way (a round is never half stored) and drops the rest.
  ~RoundPlanner();
  RoundPlanner(const RoundPlanner&) = delete;
  RoundPlanner& operator=(const RoundPlanner&) = delete;

  /// Queues the planning of `experiment_id`'s next rounds from what the database holds; for
  /// a caller with none of its jobs queued, running or waiting to be stored. `rounds` null:
  /// they are built from `spec` first (make_adaptive_rounds).
  void plan(std::int64_t experiment_id, spec::ExperimentSpec spec,
            std::unique_ptr<AdaptiveRounds> rounds);
  std::vector<Planned> take_finished();

 private:
  struct Request {
    std::int64_t experiment_id = 0;
    spec::ExperimentSpec spec;
    std::unique_ptr<AdaptiveRounds> rounds;
  };
  void run();

  const std::string database_path_;
  const bool testing_crash_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Request> queued_;
  std::vector<Planned> finished_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace bikeofc::coordinator
