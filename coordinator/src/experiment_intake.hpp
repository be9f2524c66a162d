#pragma once
// Accepting submitted experiments off the coordinator's main thread: parsing and
// validating a spec and storing a large sweep's points take seconds, during which the
// coordinator must go on answering status requests and storing results. One thread, its
// own database connection; the main loop hands it texts and collects what it made.
// Fair to small submissions: between two transactions of a large experiment's points
// (kPointsPerTransaction), the submissions queued meanwhile are accepted whole, each with a
// connection of its own, so that a small spec submitted behind a million-point sweep waits
// for one transaction of it (and its own parsing), not for all of it (25 s).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::coordinator {

class ExperimentIntake {
 public:
  struct Accepted {
    std::int64_t id = 0;
    spec::ExperimentSpec spec;
  };
  /// An experiment of the spec stored before ("resume, never redo"; ResultStore::same_spec),
  /// which the submission is answered with instead of a duplicate.
  struct Existing {
    std::int64_t id = 0;
    bool done = false;      // done: its results are the answer; else it is to be continued
    std::size_t index = 0;  // in the file
  };
  struct Finished {
    std::string request_id;
    std::vector<Accepted> experiments;  // stored now, in the order of the file
    std::vector<std::size_t> indexes;   // of experiments, in the file
    std::vector<Existing> existing;
    bool invalid = false;  // a bad spec (the client exits 2)
    std::string error;     // set when nothing was accepted
  };

  /// `testing_pause`: waited after each transaction of a large experiment's points (tests).
  ExperimentIntake(std::string database_path, spec::SpecLimits limits, std::string core_version,
                   std::chrono::milliseconds testing_pause = {});
  ~ExperimentIntake();
  ExperimentIntake(const ExperimentIntake&) = delete;
  ExperimentIntake& operator=(const ExperimentIntake&) = delete;

  /// Queues a submission; its Finished comes out of take_finished() later. `fresh`: store
  /// every experiment anew, also one whose spec is stored already (`--new`).
  void submit(const std::string& request_id, std::string text, bool fresh = false);
  /// True while a submission of this request id is queued or being accepted.
  bool pending(const std::string& request_id) const;
  std::vector<Finished> take_finished();

 private:
  void run();
  /// `fresh`: a copy even of a spec stored before; `between`: accepts the queued submissions
  /// between transactions of the points (false: nothing).
  Finished accept(const std::string& request_id, const std::string& text, bool fresh, bool between);
  /// Accepts every queued submission now (called between a large one's transactions).
  void accept_queued();
  /// Whether the request `request_id` was submitted with `fresh` (and forgets it).
  bool take_fresh(const std::string& request_id);

  const std::string database_path_;
  const spec::SpecLimits limits_;
  const std::string core_version_;
  const std::chrono::milliseconds testing_pause_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::pair<std::string, std::string>> queued_;  // (request id, text)
  std::vector<std::string> working_on_;  // the request ids being accepted (at most two)
  std::vector<Finished> finished_;
  std::set<std::string> fresh_;  // request ids submitted with `fresh`
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace bikeofc::coordinator
