#pragma once
// The time series of one trial as CSV: written by `bikeofc trial --trace`, read by
// `bikeofc plot-trace`.

#include <string>
#include <vector>

#include "bikeofc/core/trial.hpp"

namespace bikeofc::cli {

/// Column names, in file order.
const std::vector<std::string>& trace_columns();

/// @throws std::runtime_error if the file cannot be written.
void write_trace_csv(const std::string& path, const std::vector<core::TraceSample>& trace);

}  // namespace bikeofc::cli
