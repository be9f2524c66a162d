#pragma once
// What a stability experiment ("kind": "stability") computes at each sweep point (MODEL.md
// section 5): the linear stability of the point's delayed closed loop, without simulation.
// The loops themselves are in ofc_loop_matrix (core/src), pd_rider_linearisation and
// characteristic_roots.

#include <optional>

#include "bikeofc/core/point_spec.hpp"
#include "bikeofc/core/record_fields.hpp"

namespace bikeofc::core {

/// The sampled closed loop that run_trial simulates, with its delay lines (delays in whole
/// control intervals): its spectral radius.
struct DiscreteStability {
  double spectral_radius = 0.0;  // largest |eigenvalue| of the loop's one-interval matrix
  bool stable = false;           // spectral_radius < 1
  int motor_intervals = 0;       // the OFC's n_m and n_s (0 for the PD rider)
  int sensory_intervals = 0;
  double control_interval = 0.0;  // h [s]
  int dimension = 0;              // size of the augmented state
};

/// The PD rider's continuous-time loop with the delays as given: its rightmost root. On the
/// bikebot the loop is of neutral type and `stable` also needs its difference operator stable
/// (CharacteristicRoots::stable); c_D itself is not stored.
struct ContinuousStability {
  double spectral_abscissa = 0.0;
  double rightmost_frequency = 0.0;
  bool stable = false;
  double residual = 0.0;
};

struct PointStability {
  DiscreteStability sampled;                      // the discrete loop that run_trial simulates
  std::optional<ContinuousStability> continuous;  // the PD rider only
};

/// The reported fields of DiscreteStability (motor_intervals and sensory_intervals follow
/// from the point and are not reported), and of ContinuousStability; as for
/// BIKEOFC_TRIAL_RESULT_FIELDS, X applies to (member, name, unit, help) and the IDL
/// SampledStability and ContinuousStability have a member of each name.
#define BIKEOFC_SAMPLED_STABILITY_FIELDS(X)                           \
  X(spectral_radius, "spectral_radius", "",                           \
    "largest |eigenvalue| of the sampled closed loop with "           \
    "its delay lines (delays in whole control intervals)")            \
  X(stable, "stable", "", "spectral_radius < 1")                      \
  X(dimension, "dimension", "", "size of the loop's augmented state") \
  X(control_interval, "control_interval", "s", "the control interval h")
#define BIKEOFC_CONTINUOUS_STABILITY_FIELDS(X)                                                     \
  X(spectral_abscissa, "spectral_abscissa", "1/s",                                                 \
    "real part of the rightmost characteristic root")                                              \
  X(rightmost_frequency, "rightmost_frequency", "rad/s", "|imaginary part| of the rightmost root") \
  X(stable, "continuous_stable", "",                                                               \
    "spectral_abscissa < 0 (on the bikebot, a neutral loop, also its difference operator's "       \
    "roots in the left half-plane)")                                                               \
  X(residual, "residual", "",                                                                      \
    "relative residual of the characteristic matrix at the rightmost root")

template <>
struct RecordFields<DiscreteStability> {
  using Record = DiscreteStability;
  static constexpr std::tuple fields{BIKEOFC_SAMPLED_STABILITY_FIELDS(BIKEOFC_RECORD_FIELD)};
};
template <>
struct RecordFields<ContinuousStability> {
  using Record = ContinuousStability;
  static constexpr std::tuple fields{BIKEOFC_CONTINUOUS_STABILITY_FIELDS(BIKEOFC_RECORD_FIELD)};
};
static_assert(field_count<ContinuousStability> == member_count<ContinuousStability>(),
              "every member of ContinuousStability is listed");

/// Designs the controller of `spec` and analyses its delayed closed loop (for a pd_delay
/// point: the sampled PD loop, pd_rider_discrete_loop).
/// @throws std::invalid_argument if validate(spec) fails; std::runtime_error if a DARE fails.
DiscreteStability discrete_stability(const PointSpec& spec);

/// discrete_stability(spec), plus pd_rider_continuous_stability(spec) for a pd_delay point.
/// @throws as those do.
PointStability point_stability(const PointSpec& spec);

}  // namespace bikeofc::core
