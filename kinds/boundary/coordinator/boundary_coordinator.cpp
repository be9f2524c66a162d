#include "boundary/coordinator/boundary_coordinator.hpp"

#include "boundary/coordinator/boundary_rounds.hpp"

namespace bikeofc::coordinator {
namespace {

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

std::unique_ptr<AdaptiveRounds> CoordinatorKind<spec::BoundaryComputation>::rounds(
    std::int64_t experiment_id, const spec::ExperimentSpec& experiment) {
  return std::make_unique<AdaptiveBoundaries>(experiment_id, experiment);
}

}  // namespace bikeofc::coordinator
