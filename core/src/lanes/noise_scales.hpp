#pragma once
// The noise of a trial per control interval (MODEL.md section 6 item 4).

#include <cmath>

#include "bikeofc/core/controller_spec.hpp"

namespace bikeofc::core {

struct NoiseScales {
  double steer, hip, sensor;
};

inline NoiseScales noise_scales(const ControllerSpec& controller, double h) {
  const NoiseAmplitudes& c = controller.noise;
  if (controller.noise_model == NoiseModel::paper) {
    return {std::sqrt(h * c.steer), std::sqrt(h * c.hip), std::sqrt(h * c.sensor)};
  }
  return {std::sqrt(c.steer / h), std::sqrt(c.hip / h), std::sqrt(c.sensor / h)};
}

}  // namespace bikeofc::core
