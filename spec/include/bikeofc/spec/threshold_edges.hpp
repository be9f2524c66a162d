#pragma once
// The thresholds of each grid point of a threshold experiment (docs/ADAPTIVE.md): one, or a
// window's two edges, each with its part of the stimulus range, its curve's shape and where
// its trial numbers start. The coordinator places trials by them, the CLI draws them.

#include <cstdint>
#include <string>
#include <vector>

#include "bikeofc/spec/computation.hpp"

namespace bikeofc::spec {

struct ThresholdEdge {
  std::string name;                   // "single", or a window's "lower" and "upper"
  analysis::StimulusAxis axis;        // its part of the stimulus range: u is measured on it
  analysis::PsychometricShape shape;  // a lower edge falls, an upper one rises
  std::int64_t first_trial = 0;       // its trials are numbered from here: 0, or (upper) the budget
};

/// {single}, or {lower on [low, inside], upper on [inside, high]} for a window.
std::vector<ThresholdEdge> threshold_edges(const ThresholdComputation& computation);

/// Where a threshold's credible interval [interval_low, interval_high] (stimulus units) lies
/// in the range of its edge `edge_name`: "below" or "above" when it reaches the range's low or
/// high end (within one cell of the prior's threshold grid) and not the other, so that the
/// threshold may lie beyond the range, which the levels on it cannot tell; "inside"
/// otherwise. @throws std::invalid_argument for an edge the computation does not have.
const char* threshold_range_side(const ThresholdComputation& computation,
                                 const std::string& edge_name, double interval_low,
                                 double interval_high);

/// The stimulus value of level `index` in [0, levels): the sweep's value, bit for bit.
double threshold_level(const ThresholdComputation& computation, std::int64_t index);

}  // namespace bikeofc::spec
