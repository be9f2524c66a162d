#include "trace_csv.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace bikeofc::cli {

const std::vector<std::string>& trace_columns() {
  static const std::vector<std::string> columns{"t",
                                                "delta",
                                                "phi1",
                                                "phi2",
                                                "delta_rate",
                                                "phi1_rate",
                                                "phi2_rate",
                                                "delta_hat",
                                                "phi1_hat",
                                                "phi2_hat",
                                                "delta_rate_hat",
                                                "phi1_rate_hat",
                                                "phi2_rate_hat",
                                                "steer_torque",
                                                "hip_torque",
                                                "curvature",
                                                "cog_lean"};
  return columns;
}

void write_trace_csv(const std::string& path, const std::vector<core::TraceSample>& trace) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write trace file " + path);
  const auto& columns = trace_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << "\n";
  char number[32];
  auto put = [&](double value, bool first = false) {
    std::snprintf(number, sizeof number, "%.17g", value);  // round-trip precision
    if (!first) out << ',';
    out << number;
  };
  for (const core::TraceSample& s : trace) {
    put(s.time, true);
    for (int i = 0; i < 6; ++i) put(s.state(i));
    for (int i = 0; i < 6; ++i) put(s.estimate(i));
    put(s.input(0));
    put(s.input(1));
    put(s.curvature);
    put(s.cog_lean);
    out << "\n";
  }
  if (!out) throw std::runtime_error("error writing trace file " + path);
}

}  // namespace bikeofc::cli
