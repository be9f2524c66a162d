#include "stability_rate.hpp"

#include <cmath>

namespace bikeofc::cli {

double stability_rate(const core::PointStability& stability) {
  if (stability.continuous) return stability.continuous->spectral_abscissa;
  return std::log(stability.sampled.spectral_radius) / stability.sampled.control_interval;
}

}  // namespace bikeofc::cli
