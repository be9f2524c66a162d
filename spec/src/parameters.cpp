#include "parameters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bikeofc::spec::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Range open_closed(double low, double high) { return {low, true, high, false}; }
Range closed(double low, double high) { return {low, false, high, false}; }

// Shorthands for the table below: a number or a choice parameter with its accessors.
Parameter number(std::string_view name, Range range, void (*set)(core::PointSpec&, double),
                 double (*get)(const core::PointSpec&)) {
  return {name, ParameterType::number, range, {}, set, get, nullptr, nullptr};
}
Parameter choice(std::string_view name, std::vector<std::string_view> choices,
                 void (*set)(core::PointSpec&, std::string_view),
                 std::string_view (*get)(const core::PointSpec&)) {
  return {name, ParameterType::choice, {}, std::move(choices), nullptr, nullptr, set, get};
}

// Ranges as core::validate (core/src/point_spec.cpp) checks them, which is authoritative;
// checking them here too lets the parser name the exact place in the document.
std::vector<Parameter> make_parameters() {
  using core::PointSpec;
  std::vector<Parameter> table;
  // Model options (MODEL.md sections 1 and 6).
  table.push_back(number(
      "speed", open_closed(0, 20), [](PointSpec& p, double v) { p.model.speed = v; },
      [](const PointSpec& p) { return p.model.speed; }));
  table.push_back(number(
      "gravity", open_closed(0, 100), [](PointSpec& p, double v) { p.model.gravity = v; },
      [](const PointSpec& p) { return p.model.gravity; }));
  table.push_back(choice(
      "damping", {"literal", "critical"},
      [](PointSpec& p, std::string_view s) {
        p.model.joints.damping =
            s == "critical" ? core::DampingConvention::critical : core::DampingConvention::literal;
      },
      [](const PointSpec& p) -> std::string_view {
        return p.model.joints.damping == core::DampingConvention::critical ? "critical" : "literal";
      }));
  table.push_back(number(
      "damping_ratio", closed(0, 10),
      [](PointSpec& p, double v) { p.model.joints.damping_ratio = v; },
      [](const PointSpec& p) { return p.model.joints.damping_ratio; }));
  table.push_back(number(
      "time_constant", open_closed(0, 10),
      [](PointSpec& p, double v) { p.model.joints.time_constant = v; },
      [](const PointSpec& p) { return p.model.joints.time_constant; }));
  table.push_back(choice(
      "hip_torque", {"internal", "upper_body"},
      [](PointSpec& p, std::string_view s) {
        p.model.hip_torque =
            s == "upper_body" ? core::HipTorqueForm::upper_body : core::HipTorqueForm::internal;
      },
      [](const PointSpec& p) -> std::string_view {
        return p.model.hip_torque == core::HipTorqueForm::upper_body ? "upper_body" : "internal";
      }));
  table.push_back(choice(
      "slip_angle", {"linear", "exact"},
      [](PointSpec& p, std::string_view s) {
        p.model.slip_angle =
            s == "exact" ? core::SlipAngleForm::exact : core::SlipAngleForm::linear;
      },
      [](const PointSpec& p) -> std::string_view {
        return p.model.slip_angle == core::SlipAngleForm::exact ? "exact" : "linear";
      }));
  // Controller (MODEL.md sections 3 and 5).
  table.push_back(choice(
      "controller", {"ofc", "pd_delay"},
      [](PointSpec& p, std::string_view s) {
        p.controller.kind = s == "pd_delay" ? core::ControllerKind::pd_delay : core::ControllerKind::ofc;
      },
      [](const PointSpec& p) -> std::string_view { return core::to_string(p.controller.kind); }));
  table.push_back(number(
      "noise", open_closed(0, 10),
      [](PointSpec& p, double v) { p.controller.noise = core::NoiseAmplitudes::uniform(v); },
      [](const PointSpec& p) {
        const auto& n = p.controller.noise;
        return n.steer == n.hip && n.hip == n.sensor ? n.steer : kNaN;
      }));
  table.push_back(number(
      "noise_steer", closed(0, 10), [](PointSpec& p, double v) { p.controller.noise.steer = v; },
      [](const PointSpec& p) { return p.controller.noise.steer; }));
  table.push_back(number(
      "noise_hip", closed(0, 10), [](PointSpec& p, double v) { p.controller.noise.hip = v; },
      [](const PointSpec& p) { return p.controller.noise.hip; }));
  table.push_back(number(
      "noise_sensor", open_closed(0, 10),
      [](PointSpec& p, double v) { p.controller.noise.sensor = v; },
      [](const PointSpec& p) { return p.controller.noise.sensor; }));
  table.push_back(number(
      "motor_fraction", open_closed(0, 1000),
      [](PointSpec& p, double v) { p.controller.motor_fraction = v; },
      [](const PointSpec& p) { return p.controller.motor_fraction; }));
  table.push_back(number(
      "sensor_fraction", open_closed(0, 1000),
      [](PointSpec& p, double v) { p.controller.sensor_fraction = v; },
      [](const PointSpec& p) { return p.controller.sensor_fraction; }));
  table.push_back(number(
      "speed_fraction", open_closed(0, 10),
      [](PointSpec& p, double v) { p.controller.speed_fraction = v; },
      [](const PointSpec& p) { return p.controller.speed_fraction; }));
  table.push_back(choice(
      "kalman", {"predictor", "current"},
      [](PointSpec& p, std::string_view s) {
        p.controller.kalman_form =
            s == "current" ? core::KalmanForm::current : core::KalmanForm::predictor;
      },
      [](const PointSpec& p) -> std::string_view {
        return p.controller.kalman_form == core::KalmanForm::current ? "current" : "predictor";
      }));
  table.push_back(choice(
      "noise_model", {"paper", "white"},
      [](PointSpec& p, std::string_view s) {
        p.controller.noise_model = s == "white" ? core::NoiseModel::white : core::NoiseModel::paper;
      },
      [](const PointSpec& p) -> std::string_view {
        return p.controller.noise_model == core::NoiseModel::white ? "white" : "paper";
      }));
  table.push_back(number(
      "motor_delay", closed(0, 2), [](PointSpec& p, double v) { p.controller.motor_delay = v; },
      [](const PointSpec& p) { return p.controller.motor_delay; }));
  table.push_back(number(
      "sensory_delay", closed(0, 2), [](PointSpec& p, double v) { p.controller.sensory_delay = v; },
      [](const PointSpec& p) { return p.controller.sensory_delay; }));
  table.push_back(choice(
      "delay_compensation", {"naive", "predictive"},
      [](PointSpec& p, std::string_view s) {
        p.controller.delay_compensation =
            s == "predictive" ? core::DelayCompensation::predictive : core::DelayCompensation::naive;
      },
      [](const PointSpec& p) -> std::string_view {
        return p.controller.delay_compensation == core::DelayCompensation::predictive ? "predictive" : "naive";
      }));
  table.push_back(number(
      "cost_steer", closed(0, 1e6), [](PointSpec& p, double v) { p.controller.cost.steer = v; },
      [](const PointSpec& p) { return p.controller.cost.steer; }));
  table.push_back(number(
      "cost_upper_body", closed(0, 1e6),
      [](PointSpec& p, double v) { p.controller.cost.upper_body = v; },
      [](const PointSpec& p) { return p.controller.cost.upper_body; }));
  table.push_back(number(
      "effort_steer", open_closed(0, 1e6),
      [](PointSpec& p, double v) { p.controller.cost.effort_steer = v; },
      [](const PointSpec& p) { return p.controller.cost.effort_steer; }));
  table.push_back(number(
      "effort_hip", open_closed(0, 1e6),
      [](PointSpec& p, double v) { p.controller.cost.effort_hip = v; },
      [](const PointSpec& p) { return p.controller.cost.effort_hip; }));
  // [W]'s PD rider (MODEL.md section 5): "subject" sets all thirteen values below, which
  // override it (they come after it in this table).
  table.push_back(choice(
      "subject", {"A", "B", "C", "D", "E", "custom"},
      [](PointSpec& p, std::string_view s) {
        if (const auto subject = core::parse_rider_subject(s)) p.controller.rider = core::wang_yi_liu_subject(*subject);
      },
      [](const PointSpec& p) -> std::string_view {
        const auto subject = core::matching_subject(p.controller.rider);
        return subject ? core::to_string(*subject) : "custom";
      }));
  using Gains = core::PdRiderGains;
  using Delays = core::PdRiderDelays;
  // Members as template arguments: a captureless lambda per field, as the table stores.
  const auto gain = [&table]<double Gains::*field>(std::string_view name) {
    table.push_back(number(
        name, closed(-1e4, 1e4), [](PointSpec& p, double v) { p.controller.rider.gains.*field = v; },
        [](const PointSpec& p) { return p.controller.rider.gains.*field; }));
  };
  gain.operator()<&Gains::kh0>("kh0");
  gain.operator()<&Gains::kh1>("kh1");
  gain.operator()<&Gains::kh2>("kh2");
  gain.operator()<&Gains::kh3>("kh3");
  gain.operator()<&Gains::kh4>("kh4");
  gain.operator()<&Gains::kb1>("kb1");
  gain.operator()<&Gains::kb2>("kb2");
  gain.operator()<&Gains::kb3>("kb3");
  gain.operator()<&Gains::kb4>("kb4");
  const auto delay = [&table]<double Delays::*field>(std::string_view name) {
    table.push_back(number(
        name, closed(0, 2), [](PointSpec& p, double v) { p.controller.rider.delays.*field = v; },
        [](const PointSpec& p) { return p.controller.rider.delays.*field; }));
  };
  delay.operator()<&Delays::tau1>("tau1");
  delay.operator()<&Delays::tau2>("tau2");
  delay.operator()<&Delays::tau3>("tau3");
  delay.operator()<&Delays::tau4>("tau4");
  // Trial (MODEL.md sections 4 and 6 item 5).
  table.push_back(number(
      "max_curvature", open_closed(0, 100),
      [](PointSpec& p, double v) { p.trial.max_curvature = v; },
      [](const PointSpec& p) { return p.trial.max_curvature; }));
  table.push_back(number(
      "max_steer_angle", open_closed(0, 1.5707963267948966),
      [](PointSpec& p, double v) { p.trial.max_steer_angle = v; },
      [](const PointSpec& p) { return p.trial.max_steer_angle; }));
  return table;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above_value = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above_value;
    }
  }
  return row[b.size()];
}

std::string format_bound(double value) { return nlohmann::json(value).dump(); }

}  // namespace

bool Range::contains(double value) const {
  if (!std::isfinite(value)) return false;
  const bool low_ok = low_open ? value > low : value >= low;
  const bool high_ok = high_open ? value < high : value <= high;
  return low_ok && high_ok;
}

std::string Range::describe() const {
  // Bounds print as the shortest round-trip decimal, like the values in messages.
  auto bound = [](double v) {
    return v == std::floor(v) && std::fabs(v) < 1e15 ? std::to_string(static_cast<long long>(v))
                                                     : format_bound(v);
  };
  if (std::isinf(high)) return (low_open ? "> " : ">= ") + bound(low);
  return std::string(low_open ? "(" : "[") + bound(low) + ", " + bound(high) +
         (high_open ? ")" : "]");
}

const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> table = make_parameters();
  return table;
}

const Parameter* find_parameter(std::string_view name) {
  for (const auto& parameter : parameters()) {
    if (parameter.name == name) return &parameter;
  }
  return nullptr;
}

std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string_view>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 3;
  for (auto candidate : candidates) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = std::string(candidate);
    }
  }
  return best;
}

std::string quoted_list(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += '"';
    out += names[i];
    out += '"';
  }
  return out;
}

std::string show(const nlohmann::json& value) {
  // Ill-formed UTF-8 (possible in a document built in code) is shown replaced, not thrown.
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

std::string type_name(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return "an integer";
    case nlohmann::json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

std::string pointer_child(const std::string& pointer, std::string_view key) {
  std::string out = pointer;
  out += '/';
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string pointer_child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string_view model_name(core::ModelKind kind) {
  return kind == core::ModelKind::bdp ? "bdp" : "sdp";
}
std::optional<core::ModelKind> parse_model(std::string_view name) {
  if (name == "sdp") return core::ModelKind::sdp;
  if (name == "bdp") return core::ModelKind::bdp;
  return std::nullopt;
}
std::string_view integrator_name(core::IntegratorKind kind) {
  return kind == core::IntegratorKind::rk4 ? "rk4" : "dopri5";
}
std::optional<core::IntegratorKind> parse_integrator(std::string_view name) {
  if (name == "dopri5") return core::IntegratorKind::dopri5;
  if (name == "rk4") return core::IntegratorKind::rk4;
  return std::nullopt;
}

}  // namespace bikeofc::spec::detail
