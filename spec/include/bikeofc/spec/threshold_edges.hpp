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

/// The stimulus value of level `index` in [0, levels): the sweep's value, bit for bit.
double threshold_level(const ThresholdComputation& computation, std::int64_t index);

}  // namespace bikeofc::spec
