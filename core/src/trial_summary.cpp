#include "bikeofc/core/trial_summary.hpp"

#include <algorithm>
#include <optional>

#include "bikeofc/core/check.hpp"

namespace bikeofc::core {
namespace {

std::optional<double> value_of(double value) { return value; }
std::optional<double> value_of(const std::optional<double>& value) { return value; }

bool in_set(MeasureSet set, const TrialResult& result) {
  switch (set) {
    case MeasureSet::steady:
      return !result.skid;
    case MeasureSet::skidded:
      return result.skid;
    case MeasureSet::present:
      return true;  // value_of decides
  }
  return false;
}

}  // namespace

void MeasureMoments::add(double x) {
  if (count == 0) {
    min = max = x;
  } else {
    min = std::min(min, x);
    max = std::max(max, x);
  }
  ++count;
  const double delta = x - mean;
  mean += delta / static_cast<double>(count);
  m2 += delta * (x - mean);
}

std::vector<TrialBlockSummary> summarize_trials(std::int64_t first_trial,
                                                std::span<const TrialResult> results,
                                                std::span<const double> run_seconds) {
  BIKEOFC_CHECK(results.size() == run_seconds.size(), "a run time per trial");
  BIKEOFC_CHECK(first_trial >= 0, "trial indices are >= 0");
  std::vector<TrialBlockSummary> blocks;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const std::int64_t trial = first_trial + static_cast<std::int64_t>(i);
    if (blocks.empty() || block_start(trial) == trial) {
      blocks.emplace_back();
      blocks.back().first_trial = trial;
    }
    TrialBlockSummary& block = blocks.back();
    const TrialResult& result = results[i];
    const std::uint64_t bit = std::uint64_t{1} << (trial - block_start(trial));
    ++block.trials;
    if (result.skid) {
      ++block.skids;
      block.skid_bits |= bit;
    }
    if (result.fell) {
      ++block.falls;
      block.fell_bits |= bit;
    }
#define BIKEOFC_ADD_MEASURE(member, set)              \
  if (in_set(set, result)) {                          \
    if (const auto value = value_of(result.member)) { \
      block.member.add(*value);                       \
    }                                                 \
  }
    BIKEOFC_SUMMARY_MEASURES(BIKEOFC_ADD_MEASURE)
#undef BIKEOFC_ADD_MEASURE
    block.run_seconds += run_seconds[i];
  }
  return blocks;
}

}  // namespace bikeofc::core
