#include "threshold/coordinator/threshold_coordinator.hpp"

#include "threshold/coordinator/threshold_rounds.hpp"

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

}  // namespace

std::unique_ptr<AdaptiveRounds> CoordinatorKind<spec::ThresholdComputation>::rounds(
    std::int64_t experiment_id, const spec::ExperimentSpec& experiment) {
  return std::make_unique<AdaptiveThresholds>(experiment_id, experiment);
}

}  // namespace bikeofc::coordinator
