#pragma once
// The one number a stability map colours and a boundary traces: the spectral abscissa [1/s]
// of a point's loop. The PD rider's continuous loop's (the database's spectral_abscissa) or,
// for OFC, log(spectral_radius) / h of the sampled loop: the same quantity for the loop the
// trials simulate. Below zero is stable.

#include "bikeofc/core/point_stability.hpp"

namespace bikeofc::core {

double stability_rate(const PointStability& stability);

}  // namespace bikeofc::core
