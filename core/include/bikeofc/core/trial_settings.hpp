#pragma once
// How one closed-loop trial is run (MODEL.md section 4).

#include <cstdint>

#include "bikeofc/core/trial_result.hpp"

namespace bikeofc::core {

enum class IntegratorKind { dopri5, rk4 };

/// Where a trial's noise comes from. `independent`: the key (seed, point, trial), so every
/// point draws its own noise. `common`: (seed, trial) alone, so trial k of every point (and
/// of every experiment with the same seed, dt and duration) is driven by the same noise, and
/// two points compare trial by trial (common random numbers, a variance reduction).
enum class RandomNumbers { independent, common };

struct TrialSettings {
  double duration = 60.0;  // [s]
  double dt = 0.01;        // [s]; the control interval is h = 2 dt
  IntegratorKind integrator = IntegratorKind::dopri5;
  // RK4 steps per control interval. One step of h = 0.02 s is enough: the fastest plant
  // modes have |lambda h| < 0.2, and the trial metrics agree with 16 steps to ~1e-7
  // (tests/core/trial_test.cpp), far inside Dormand-Prince's default tolerance.
  int rk4_substeps = 1;
  double relative_tolerance = 1e-3;  // Dormand-Prince, as ode45's defaults
  double absolute_tolerance = 1e-6;
  double max_curvature = 0.3969;  // [1/m]: skid threshold of [M]
  double max_steer_angle = 1.4;   // [rad]: beyond it the trial has failed (section 6 item 5)
  // [rad] phi1 at t = 0 (the rest of the state starts at 0; the delay lines hold the
  // noise-free measurement of this initial state). For stability tests started off upright;
  // [M]'s trials start upright (0).
  double initial_lean = 0.0;
  RandomNumbers random_numbers = RandomNumbers::independent;
  double control_interval() const { return 2.0 * dt; }
};

const char* to_string(IntegratorKind kind);
const char* to_string(RandomNumbers random_numbers);

/// The key a trial's noise is drawn from: `key` itself for independent random numbers, and
/// for common ones the key with the point replaced by one that no sweep point has.
TrialKey noise_key(const TrialKey& key, RandomNumbers random_numbers);

}  // namespace bikeofc::core
