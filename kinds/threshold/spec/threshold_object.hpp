#pragma once
// The "threshold" object of a "kind": "threshold" experiment (docs/ADAPTIVE.md):
//
//   "threshold": {
//     "stimulus": "noise",              a numeric point parameter, not in parameters or sweep
//     "range": [0.1, 10],               its low and high ends, inside the parameter's range
//     "scale": "log",                   "linear" (default) or "log" (low > 0)
//     "levels": 41,                     candidate levels on the range, [5, 1001]
//     "target": 0.05,                   skid probability at the threshold, (0, 1)
//     "direction": "rising",            "rising" (default) or "falling"; or instead
//     "window": {"inside": 1.0},        two edges, falling below and rising above `inside`
//     "interval_width": 0.2,            stop when the interval is this narrow (stimulus units)
//     "trial_budget": 2000,             stop after this many trials, [1, 100000] per threshold
//     "round_size": 32,                 trials per threshold per round, [1, 10000]
//     "credibility": 0.95,              of the interval, (0, 1)
//     "link": "logistic",               or "weibull"
//     "prior": {"threshold_points": 201, "slope": [2, 300], "slope_points": 16,
//               "lapse_max": 0.02, "lapse_points": 3}
//   }
//
// At least one of interval_width and trial_budget is given; without a budget it is 10,000.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bikeofc/spec/computation.hpp"
#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec::detail {

/// The keys of the threshold object and of its prior, for the schema and "did you mean".
const std::vector<std::string_view>& threshold_fields();
const std::vector<std::string_view>& threshold_prior_fields();

/// Reads the threshold object at `pointer`, adding one SpecError per broken rule (the field,
/// its value and what is allowed). std::nullopt when any rule is broken.
std::optional<ThresholdComputation> parse_threshold(const nlohmann::json& value,
                                                    const std::string& pointer,
                                                    std::vector<SpecError>& errors);

}  // namespace bikeofc::spec::detail
