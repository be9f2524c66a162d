// The names of the enumerated options (enum_names.hpp), as experiment specs, point JSON, the
// CLI and the result database spell them. No switch has a default: -Wswitch names the place
// a new enumerator must reach. A value that is no enumerator gives nullptr.

#include "enum_names.hpp"

namespace bikeofc::core {

const char* to_string(ModelKind kind) {
  switch (kind) {
    case ModelKind::sdp:
      return "sdp";
    case ModelKind::bdp:
      return "bdp";
    case ModelKind::bikebot:
      return "bikebot";
  }
  return nullptr;
}

const char* to_string(DampingConvention convention) {
  switch (convention) {
    case DampingConvention::literal:
      return "literal";
    case DampingConvention::critical:
      return "critical";
  }
  return nullptr;
}

const char* to_string(HipTorqueForm form) {
  switch (form) {
    case HipTorqueForm::internal:
      return "internal";
    case HipTorqueForm::upper_body:
      return "upper_body";
  }
  return nullptr;
}

const char* to_string(SlipAngleForm form) {
  switch (form) {
    case SlipAngleForm::linear:
      return "linear";
    case SlipAngleForm::exact:
      return "exact";
  }
  return nullptr;
}

const char* to_string(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::ofc:
      return "ofc";
    case ControllerKind::pd_delay:
      return "pd_delay";
  }
  return nullptr;
}

const char* to_string(KalmanForm form) {
  switch (form) {
    case KalmanForm::predictor:
      return "predictor";
    case KalmanForm::current:
      return "current";
  }
  return nullptr;
}

const char* to_string(NoiseModel model) {
  switch (model) {
    case NoiseModel::paper:
      return "paper";
    case NoiseModel::white:
      return "white";
  }
  return nullptr;
}

const char* to_string(DelayCompensation compensation) {
  switch (compensation) {
    case DelayCompensation::naive:
      return "naive";
    case DelayCompensation::predictive:
      return "predictive";
    case DelayCompensation::predictive_printed:
      return "predictive_printed";
    case DelayCompensation::predictive_from_measurement:
      return "predictive_from_measurement";
  }
  return nullptr;
}

const char* to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::dopri5:
      return "dopri5";
    case IntegratorKind::rk4:
      return "rk4";
  }
  return nullptr;
}

const char* to_string(RandomNumbers random_numbers) {
  switch (random_numbers) {
    case RandomNumbers::independent:
      return "independent";
    case RandomNumbers::common:
      return "common";
  }
  return nullptr;
}

const char* to_string(RiderSubject subject) {
  switch (subject) {
    case RiderSubject::A:
      return "A";
    case RiderSubject::B:
      return "B";
    case RiderSubject::C:
      return "C";
    case RiderSubject::D:
      return "D";
    case RiderSubject::E:
      return "E";
    case RiderSubject::mean:
      return "mean";
    case RiderSubject::mean_minus_sd:
      return "mean-sd";
    case RiderSubject::mean_plus_sd:
      return "mean+sd";
  }
  return nullptr;
}

std::optional<RiderSubject> parse_rider_subject(std::string_view name) {
  return parse_enum<RiderSubject>(name);
}

}  // namespace bikeofc::core
