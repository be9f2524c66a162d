#pragma once
// The uncontrolled plants' eigenvalues against forward speed (`bikeofc eigen`), and the
// speeds at which their stability changes (for the Meijaard bicycle: weave and capsize).

#include <complex>
#include <functional>
#include <vector>

#include "bikeofc/core/model_spec.hpp"

namespace bikeofc::core {

/// Eigenvalues in a fixed order: real part descending, then imaginary part descending.
using Spectrum = std::vector<std::complex<double>>;

/// The plant of `model` linearised upright (MODEL.md sections 1 and 2) at forward speed
/// `speed`, with its passive joints (stiffness and damping by model.joints): 6 eigenvalues
/// of the state [delta, phi1, phi2, rates].
Spectrum plant_spectrum(const ModelSpec& model, double speed);

/// The BDP's bicycle alone (model.bdp.bicycle, the benchmark equations of [MP], no upper
/// body, no joint stiffness): 4 eigenvalues of [phi, delta, rates].
Spectrum bicycle_spectrum(const ModelSpec& model, double speed);

/// A speed at which the rightmost eigenvalue crosses the imaginary axis.
struct StabilityChange {
  double speed;      // [m/s], bisected to 1e-10 m/s
  bool stabilising;  // stable above this speed (and unstable below)
  bool oscillatory;  // the crossing eigenvalue is a complex pair (weave-like); else real
                     // (capsize-like)
};

/// The stability changes of `spectrum(speed)` between consecutive `speeds` (ascending):
/// every bracket whose ends differ in the sign of the rightmost real part is bisected. A
/// change and its reversal inside one bracket are not seen: pass a grid fine enough.
std::vector<StabilityChange> stability_changes(const std::function<Spectrum(double)>& spectrum,
                                               const std::vector<double>& speeds);

}  // namespace bikeofc::core
