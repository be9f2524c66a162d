#include "round_planner.hpp"

#include <signal.h>
#include <unistd.h>

#include <exception>

#include "bikeofc/protocol/service_log.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::coordinator {

RoundPlanner::RoundPlanner(std::string database_path, bool testing_crash)
    : database_path_(std::move(database_path)),
      testing_crash_(testing_crash),
      thread_([this] { run(); }) {}

RoundPlanner::~RoundPlanner() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void RoundPlanner::plan(std::int64_t experiment_id, spec::ExperimentSpec spec,
                        std::unique_ptr<AdaptiveRounds> rounds) {
  {
    std::lock_guard lock(mutex_);
    queued_.push_back({experiment_id, std::move(spec), std::move(rounds)});
  }
  wake_.notify_all();
}

std::vector<RoundPlanner::Planned> RoundPlanner::take_finished() {
  std::lock_guard lock(mutex_);
  return std::exchange(finished_, {});
}

void RoundPlanner::run() {
  std::unique_ptr<storage::ResultStore> store;  // opened at the first planning
  for (;;) {
    Request request;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queued_.empty(); });
      if (stopping_) return;
      request = std::move(queued_.front());
      queued_.pop_front();
    }
    if (testing_crash_) {
      protocol::log_line("coordinator", "BIKEOFC_TESTING_CRASH_PLANNING: dying as planning starts");
      ::kill(::getpid(), SIGKILL);
    }
    Planned planned;
    planned.experiment_id = request.experiment_id;
    try {
      if (!store) store = std::make_unique<storage::ResultStore>(database_path_);
      if (!request.rounds)
        request.rounds = make_adaptive_rounds(request.experiment_id, request.spec);
      planned.jobs = request.rounds->advance(*store);
    } catch (const std::exception& error) {
      planned.error = error.what();
    }
    planned.rounds = std::move(request.rounds);
    std::lock_guard lock(mutex_);
    finished_.push_back(std::move(planned));
  }
}

}  // namespace bikeofc::coordinator
