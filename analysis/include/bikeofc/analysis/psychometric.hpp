#pragma once
// The psychometric model of adaptive threshold experiments: the probability of a skid as a
// function of one stimulus (noise, speed fraction, delay), docs/ADAPTIVE.md.
//
// The stimulus enters as u in [0, 1], its place in the axis range: u = (x - low) / (high - low)
// on a linear axis, (ln x - ln low) / (ln high - ln low) on a log axis (StimulusAxis). On u,
//
//   P(skid | u) = lapse_low + (1 - lapse_low - lapse_high) * F(s * slope * (u - threshold) +
//   F^-1(target))
//
// with s = +1 for a rising curve (skids grow with the stimulus) and -1 for a falling one. The
// location parameter is the threshold itself: the lapse-free curve F reaches `target` at
// u = threshold, whatever the slope; the lapses are trials that skid or survive whatever the
// stimulus, there to keep a stray outcome from dragging the threshold. F is the logistic, or
// the Gumbel CDF 1 - exp(-e^z), which on a log axis is the Weibull function of x.

#include <optional>
#include <string>
#include <string_view>

namespace bikeofc::analysis {

/// The sigmoid F of the model: logistic 1 / (1 + e^-z), or weibull 1 - exp(-e^z).
enum class PsychometricLink { logistic, weibull };
std::string_view to_string(PsychometricLink link);
std::optional<PsychometricLink> parse_psychometric_link(std::string_view name);

/// Whether the skid probability rises or falls with the stimulus. A window (the speed window
/// of study 3) has a falling edge at its low end and a rising edge at its high end.
enum class SkidDirection { rising, falling };
std::string_view to_string(SkidDirection direction);

/// F(z).
double link_cdf(PsychometricLink link, double z);
/// F^-1(p), 0 < p < 1.
double link_quantile(PsychometricLink link, double p);

/// The part of the model fixed by the experiment (the link, the direction, the target skid
/// probability); the posterior is over the rest.
struct PsychometricShape {
  PsychometricLink link = PsychometricLink::logistic;
  SkidDirection direction = SkidDirection::rising;
  double target = 0.5;  // in (0, 1)
  bool operator==(const PsychometricShape&) const = default;
};

/// One curve of the model, on u.
struct PsychometricCurve {
  PsychometricShape shape;
  double threshold = 0.5;  // u where F reaches shape.target
  double slope = 10.0;     // per unit of u (per axis range), > 0
  double lapse_low = 0.0;
  double lapse_high = 0.0;

  double skid_probability(double u) const;
};

enum class AxisScale { linear, log };
std::string_view to_string(AxisScale scale);

/// A stimulus axis [low, high] and its map to u in [0, 1]. low < high; low > 0 on a log axis.
struct StimulusAxis {
  double low = 0.0;
  double high = 1.0;
  AxisScale scale = AxisScale::linear;

  double to_unit(double x) const;
  double from_unit(double u) const;
  /// Why the axis is invalid, or nothing.
  std::optional<std::string> error() const;
  bool operator==(const StimulusAxis&) const = default;
};

}  // namespace bikeofc::analysis
