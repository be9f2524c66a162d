#include "experiment_intake.hpp"

#include <algorithm>
#include <exception>
#include <thread>

#include "bikeofc/protocol/service_log.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::coordinator {

ExperimentIntake::ExperimentIntake(std::string database_path, spec::SpecLimits limits,
                                   std::string core_version,
                                   std::chrono::milliseconds testing_pause)
    : database_path_(std::move(database_path)),
      limits_(limits),
      core_version_(std::move(core_version)),
      testing_pause_(testing_pause),
      thread_([this] { run(); }) {}

ExperimentIntake::~ExperimentIntake() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void ExperimentIntake::submit(const std::string& request_id, std::string text, bool fresh) {
  {
    std::lock_guard lock(mutex_);
    if (fresh) fresh_.insert(request_id);
    queued_.emplace_back(request_id, std::move(text));
  }
  wake_.notify_all();
}

bool ExperimentIntake::pending(const std::string& request_id) const {
  std::lock_guard lock(mutex_);
  if (std::find(working_on_.begin(), working_on_.end(), request_id) != working_on_.end())
    return true;
  for (const auto& [id, text] : queued_) {
    if (id == request_id) return true;
  }
  return false;
}

std::vector<ExperimentIntake::Finished> ExperimentIntake::take_finished() {
  std::lock_guard lock(mutex_);
  return std::exchange(finished_, {});
}

void ExperimentIntake::run() {
  for (;;) {
    std::pair<std::string, std::string> next;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queued_.empty(); });
      if (stopping_) return;
      next = std::move(queued_.front());
      queued_.pop_front();
      working_on_.push_back(next.first);
    }
    const bool fresh = take_fresh(next.first);
    Finished finished = accept(next.first, next.second, fresh, /*between=*/true);
    std::lock_guard lock(mutex_);
    std::erase(working_on_, next.first);
    finished_.push_back(std::move(finished));
  }
}

void ExperimentIntake::accept_queued() {
  for (;;) {
    std::pair<std::string, std::string> next;
    {
      std::lock_guard lock(mutex_);
      if (stopping_ || queued_.empty()) return;
      next = std::move(queued_.front());
      queued_.pop_front();
      working_on_.push_back(next.first);
    }
    // Not fair in turn: one level deep, so that the large one goes on after these.
    const bool fresh = take_fresh(next.first);
    Finished finished = accept(next.first, next.second, fresh, /*between=*/false);
    std::lock_guard lock(mutex_);
    std::erase(working_on_, next.first);
    finished_.push_back(std::move(finished));
  }
}

bool ExperimentIntake::take_fresh(const std::string& request_id) {
  std::lock_guard lock(mutex_);
  return fresh_.erase(request_id) > 0;
}

ExperimentIntake::Finished ExperimentIntake::accept(const std::string& request_id,
                                                    const std::string& text, bool fresh,
                                                    bool between) {
  Finished finished;
  finished.request_id = request_id;
  std::vector<spec::ExperimentSpec> experiments;
  try {
    // Validated again here: the client's check is a courtesy, the network is not trusted.
    experiments = spec::parse_spec_text(text, limits_);
  } catch (const std::invalid_argument& error) {
    finished.invalid = true;
    finished.error = error.what();
    return finished;
  } catch (const std::exception& error) {
    finished.error = error.what();
    return finished;
  }
  try {
    storage::ResultStore store(database_path_);
    const storage::PointProgress accept_others = [this](std::int64_t, std::int64_t) {
      if (testing_pause_.count() > 0) std::this_thread::sleep_for(testing_pause_);
      accept_queued();
      return true;
    };
    for (std::size_t i = 0; i < experiments.size(); ++i) {
      spec::ExperimentSpec& experiment = experiments[i];
      if (!fresh) {
        // Resume, never redo: a spec stored before is answered with its experiment.
        const storage::ResultStore::SameSpec same = store.same_spec(experiment.hash, core_version_);
        if (same.done || same.unfinished) {
          finished.existing.push_back(
              {(same.done ? same.done : same.unfinished)->id, same.done.has_value(), i});
          continue;
        }
      }
      const std::int64_t id = store.create_experiment(
          experiment, core_version_, between ? accept_others : storage::PointProgress{});
      finished.experiments.push_back({id, std::move(experiment)});
      finished.indexes.push_back(i);
    }
  } catch (const std::exception& error) {
    // The experiments created so far stay (they are complete and queued); say what failed.
    finished.error = std::string("storing the experiment failed: ") + error.what();
    protocol::log_line("coordinator", finished.error);
  }
  return finished;
}

}  // namespace bikeofc::coordinator
