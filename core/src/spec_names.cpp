// Names of the enumerated options, as they appear in experiment specs and on the CLI.

#include "bikeofc/core/controller_spec.hpp"
#include "bikeofc/core/model_spec.hpp"
#include "bikeofc/core/trial_settings.hpp"

namespace bikeofc::core {

const char* to_string(ModelKind kind) { return kind == ModelKind::sdp ? "sdp" : "bdp"; }
const char* to_string(DampingConvention convention) {
  return convention == DampingConvention::literal ? "literal" : "critical";
}
const char* to_string(HipTorqueForm form) {
  return form == HipTorqueForm::internal ? "internal" : "upper_body";
}
const char* to_string(SlipAngleForm form) { return form == SlipAngleForm::linear ? "linear" : "exact"; }
const char* to_string(ControllerKind kind) { return kind == ControllerKind::ofc ? "ofc" : "pd_delay"; }
const char* to_string(KalmanForm form) { return form == KalmanForm::predictor ? "predictor" : "current"; }
const char* to_string(NoiseModel model) { return model == NoiseModel::paper ? "paper" : "white"; }
const char* to_string(DelayCompensation compensation) {
  return compensation == DelayCompensation::naive ? "naive" : "predictive";
}
const char* to_string(IntegratorKind kind) { return kind == IntegratorKind::dopri5 ? "dopri5" : "rk4"; }

}  // namespace bikeofc::core
