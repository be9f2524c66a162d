#pragma once
// The modelling conventions an experiment ran under (core::conventions(): the options that
// decide published conclusions), as one line for results headers and figure subtitles.

#include <string>

#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// "conventions: damping literal, hip_torque internal, ..., delay_compensation swept" (a
/// convention of the other controller left out; see `bikeofc conventions`).
std::string conventions_line(const spec::ExperimentSpec& experiment);
/// The same for a stored experiment (its spec_json).
std::string conventions_line(const storage::ExperimentRow& experiment);

}  // namespace bikeofc::cli
