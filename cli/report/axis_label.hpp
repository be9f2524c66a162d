#pragma once
// How a swept parameter is drawn on a figure's axis: its label (readable name and unit in
// gnuplot's enhanced text; a parameter without its own label shows its name as written and
// the registry's unit) and whether
// the axis is logarithmic.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bikeofc::cli {

std::string axis_label(const std::string& axis);

/// Whether `axis` reads best on a log scale: the spec sweeps it with "logspace", or its
/// values are positive and span more than a decade (largest / smallest > 20).
bool is_log_spaced(const nlohmann::json& spec, const std::string& axis,
                   const std::vector<double>& values);

}  // namespace bikeofc::cli
