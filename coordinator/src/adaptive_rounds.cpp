#include "bikeofc/coordinator/adaptive_rounds.hpp"

#include "bikeofc/coordinator/boundary_rounds.hpp"
#include "bikeofc/coordinator/threshold_rounds.hpp"

namespace bikeofc::coordinator {
namespace {

class AdaptiveThresholds final : public AdaptiveRounds {
 public:
  AdaptiveThresholds(std::int64_t id, const spec::ExperimentSpec& experiment)
      : id_(id), rounds_(id, experiment) {}
  std::vector<Job> advance(storage::ResultStore& store) override {
    // Only the trials stored since the last round: a round's planning reads its own trials,
    // not the experiment's all.
    std::vector<Job> jobs = rounds_.advance(store.trial_outcomes_after(id_, &last_row_));
    store.store_thresholds(rounds_.rows());
    return jobs;
  }
  bool done() const override { return rounds_.done(); }

 private:
  std::int64_t id_;
  ThresholdRounds rounds_;
  std::int64_t last_row_ = 0;  // the last trials row read
};

class AdaptiveBoundaries final : public AdaptiveRounds {
 public:
  AdaptiveBoundaries(std::int64_t id, const spec::ExperimentSpec& experiment)
      : id_(id), rounds_(id, experiment) {}
  std::vector<Job> advance(storage::ResultStore& store) override {
    std::vector<Job> jobs = rounds_.advance(store.stored_analyses(id_));
    store.store_boundaries(rounds_.rows());
    return jobs;
  }
  bool done() const override { return rounds_.done(); }

 private:
  std::int64_t id_;
  BoundaryRounds rounds_;
};

}  // namespace

bool is_adaptive(const spec::ExperimentSpec& experiment) {
  return std::holds_alternative<spec::ThresholdComputation>(experiment.computation) ||
         std::holds_alternative<spec::BoundaryComputation>(experiment.computation);
}

std::unique_ptr<AdaptiveRounds> make_adaptive_rounds(std::int64_t experiment_id,
                                                     const spec::ExperimentSpec& experiment) {
  if (std::holds_alternative<spec::ThresholdComputation>(experiment.computation))
    return std::make_unique<AdaptiveThresholds>(experiment_id, experiment);
  if (std::holds_alternative<spec::BoundaryComputation>(experiment.computation))
    return std::make_unique<AdaptiveBoundaries>(experiment_id, experiment);
  return nullptr;
}

}  // namespace bikeofc::coordinator
