#pragma once
// Accepting submitted experiments off the coordinator's main thread: parsing and
// validating a spec and storing a large sweep's points take seconds, during which the
// coordinator must go on answering status requests and storing results. One thread, its
// own database connection; the main loop hands it texts and collects what it made.
// Fair to small submissions: between two transactions of a large experiment's points
// (kPointsPerTransaction), the submissions queued meanwhile are accepted whole, each with a
// connection of its own, so that a small spec submitted behind a million-point sweep waits
// for one transaction of it (and its own parsing), not for all of it (25 s).

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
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
  struct Finished {
    std::string request_id;
    std::vector<Accepted> experiments;  // in the order of the file
    bool invalid = false;               // a bad spec (the client exits 2)
    std::string error;                  // set when nothing was accepted
  };

  ExperimentIntake(std::string database_path, spec::SpecLimits limits, std::string core_version);
  ~ExperimentIntake();
  ExperimentIntake(const ExperimentIntake&) = delete;
  ExperimentIntake& operator=(const ExperimentIntake&) = delete;

  /// Queues a submission; its Finished comes out of take_finished() later.
  void submit(const std::string& request_id, std::string text);
  /// True while a submission of this request id is queued or being accepted.
  bool pending(const std::string& request_id) const;
  std::vector<Finished> take_finished();

 private:
  void run();
  /// `between`: called between transactions of the points (false: nothing).
  Finished accept(const std::string& request_id, const std::string& text, bool between);
  /// Accepts every queued submission now (called between a large one's transactions).
  void accept_queued();

  const std::string database_path_;
  const spec::SpecLimits limits_;
  const std::string core_version_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::pair<std::string, std::string>> queued_;  // (request id, text)
  std::vector<std::string> working_on_;  // the request ids being accepted (at most two)
  std::vector<Finished> finished_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace bikeofc::coordinator
