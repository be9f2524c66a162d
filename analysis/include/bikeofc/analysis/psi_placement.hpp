#pragma once
// Where the next trials of a threshold go: the Psi method (Kontsevich and Tyler 1999, Vision
// Res 39:2729; QUEST+, Watson 2017, J Vis 17(3):10) with the threshold alone as the quantity
// of interest.
//
// A level's cost is the expected entropy of the posterior threshold marginal after one trial
// there: sum over outcomes o of P(o | level) H(threshold | o, level), the predictive P(o)
// from the current posterior. A round of n trials is placed greedily: the cheapest level, then
// that trial entered as a fantasised outcome (ThresholdPosterior::observe_expected with its
// predicted skid probability, what the posterior expects to learn there) and the next level
// chosen against that posterior, n times. Levels may repeat; ties go to the lowest level. The
// round depends only on the posterior, so on the stored results of earlier rounds.

#include <cstddef>
#include <vector>

#include "bikeofc/analysis/threshold_posterior.hpp"

namespace bikeofc::analysis {

/// The expected posterior entropy (nats) of the threshold after one trial at each candidate
/// level.
std::vector<double> expected_threshold_entropy(const ThresholdPosterior& posterior);

/// The candidate-level indices of a round of `trials` > 0 trials, in the order chosen.
std::vector<std::size_t> place_round(const ThresholdPosterior& posterior, int trials);

}  // namespace bikeofc::analysis
