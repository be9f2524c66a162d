#include "bikeofc/core/stability_rate.hpp"

#include <cmath>

namespace bikeofc::core {

double stability_rate(const PointStability& stability) {
  if (stability.continuous) return stability.continuous->spectral_abscissa;
  return std::log(stability.sampled.spectral_radius) / stability.sampled.control_interval;
}

}  // namespace bikeofc::core
