// The psychometric model (psychometric.hpp).

#include "bikeofc/analysis/psychometric.hpp"

#include <cmath>
#include <stdexcept>

namespace bikeofc::analysis {

std::string_view to_string(PsychometricLink link) {
  switch (link) {
    case PsychometricLink::logistic:
      return "logistic";
    case PsychometricLink::weibull:
      return "weibull";
  }
  throw std::logic_error("unknown PsychometricLink");
}

std::optional<PsychometricLink> parse_psychometric_link(std::string_view name) {
  for (const PsychometricLink link : {PsychometricLink::logistic, PsychometricLink::weibull}) {
    if (to_string(link) == name) return link;
  }
  return std::nullopt;
}

std::string_view to_string(SkidDirection direction) {
  switch (direction) {
    case SkidDirection::rising:
      return "rising";
    case SkidDirection::falling:
      return "falling";
  }
  throw std::logic_error("unknown SkidDirection");
}

std::string_view to_string(AxisScale scale) {
  switch (scale) {
    case AxisScale::linear:
      return "linear";
    case AxisScale::log:
      return "log";
  }
  throw std::logic_error("unknown AxisScale");
}

double link_cdf(PsychometricLink link, double z) {
  switch (link) {
    case PsychometricLink::logistic:
      return 1.0 / (1.0 + std::exp(-z));
    case PsychometricLink::weibull:
      return -std::expm1(-std::exp(z));
  }
  throw std::logic_error("unknown PsychometricLink");
}

double link_quantile(PsychometricLink link, double p) {
  switch (link) {
    case PsychometricLink::logistic:
      return std::log(p / (1.0 - p));
    case PsychometricLink::weibull:
      return std::log(-std::log1p(-p));
  }
  throw std::logic_error("unknown PsychometricLink");
}

double PsychometricCurve::skid_probability(double u) const {
  const double sign = shape.direction == SkidDirection::rising ? 1.0 : -1.0;
  const double z = sign * slope * (u - threshold) + link_quantile(shape.link, shape.target);
  return lapse_low + (1.0 - lapse_low - lapse_high) * link_cdf(shape.link, z);
}

double StimulusAxis::to_unit(double x) const {
  if (scale == AxisScale::log) return std::log(x / low) / std::log(high / low);
  return (x - low) / (high - low);
}

double StimulusAxis::from_unit(double u) const {
  if (scale == AxisScale::log) return low * std::exp(u * std::log(high / low));
  return low + u * (high - low);
}

std::optional<std::string> StimulusAxis::error() const {
  if (!std::isfinite(low) || !std::isfinite(high) || !(low < high)) {
    return "the range must be finite with low < high";
  }
  if (scale == AxisScale::log && !(low > 0.0)) return "a log axis needs low > 0";
  return std::nullopt;
}

}  // namespace bikeofc::analysis
