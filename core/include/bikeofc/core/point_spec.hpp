#pragma once
// Everything that defines the trials of one sweep point, and its validation.

#include <string>
#include <vector>

#include "bikeofc/core/controller_spec.hpp"
#include "bikeofc/core/model_spec.hpp"
#include "bikeofc/core/trial_settings.hpp"

namespace bikeofc::core {

struct PointSpec {
  ModelSpec model;
  ControllerSpec controller;
  TrialSettings trial;
};

/// A user error in a PointSpec. `field` is the experiment-spec parameter name (for example
/// "speed_fraction", "noise_steer", "dt"), `message` the value and what is allowed, e.g.
/// "speed_fraction = -1: must be in (0, 10]".
struct FieldError {
  std::string field;
  std::string message;
};

/// Every range violation in `spec`; empty when it can be simulated. Pure and cheap.
std::vector<FieldError> validate(const PointSpec& spec);

/// The field errors as one message, "<message>; <message>" (each message names its field).
std::string describe(const std::vector<FieldError>& errors);

/// @throws std::invalid_argument with describe(validate(spec)) if `spec` has any field error.
void throw_if_invalid(const PointSpec& spec);

}  // namespace bikeofc::core
