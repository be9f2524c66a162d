// The flat JSON form of a resolved sweep point (experiment_spec.hpp): what a job carries to
// a worker (storage keeps the parameter columns only; the spec gives the point again).
// Doubles are written by nlohmann::json in the shortest form that parses back to the same
// bits.

#include <bit>
#include <cstdint>

#include "bikeofc/spec/experiment_spec.hpp"
#include "parameters.hpp"

namespace bikeofc::spec {
namespace {

using detail::Parameter;
using detail::ParameterType;
using nlohmann::json;

// Constants that no spec parameter sets; written under "constants" only when they differ
// from the defaults, so that any PointSpec round-trips and the usual one stays small.
#define BIKEOFC_SDP_GEOMETRY_FIELDS(X) \
  X(wheelbase)                         \
  X(rear_contact_to_cog)               \
  X(lower_mass) X(lower_length) X(upper_mass) X(upper_length) X(steer_inertia)
#define BIKEOFC_BDP_GEOMETRY_FIELDS(X) \
  X(rear_contact_to_cog) X(upper_mass) X(lower_length) X(upper_length)
// clang-format reflows this list differently on every pass, so it is left as written.
// clang-format off
#define BIKEOFC_BENCHMARK_FIELDS(X)                                                   \
  X(w) X(c) X(lambda) X(g) X(rR) X(mR) X(IRxx) X(IRyy) X(xB) X(zB) X(mB) X(IBxx)      \
  X(IByy) X(IBzz) X(IBxz) X(xH) X(zH) X(mH) X(IHxx) X(IHyy) X(IHzz) X(IHxz) X(rF)    \
  X(mF) X(IFxx) X(IFyy)
// clang-format on

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Writes the fields of `object` that differ from `reference` into `out`.
json constants_json(const core::PointSpec& point) {
  const core::PointSpec defaults;
  json constants = json::object();
  json sdp = json::object();
#define X(field)                                                   \
  if (!same_bits(point.model.sdp.field, defaults.model.sdp.field)) \
    sdp[#field] = point.model.sdp.field;
  BIKEOFC_SDP_GEOMETRY_FIELDS(X)
#undef X
  json bdp = json::object();
#define X(field)                                                   \
  if (!same_bits(point.model.bdp.field, defaults.model.bdp.field)) \
    bdp[#field] = point.model.bdp.field;
  BIKEOFC_BDP_GEOMETRY_FIELDS(X)
#undef X
  json bicycle = json::object();
#define X(field)                                                                   \
  if (!same_bits(point.model.bdp.bicycle.field, defaults.model.bdp.bicycle.field)) \
    bicycle[#field] = point.model.bdp.bicycle.field;
  BIKEOFC_BENCHMARK_FIELDS(X)
#undef X
  if (!bicycle.empty()) bdp["bicycle"] = bicycle;
  if (!sdp.empty()) constants["sdp"] = sdp;
  if (!bdp.empty()) constants["bdp"] = bdp;
  if (point.controller.kind() == core::ControllerKind::ofc) {
    const core::CostWeights& cost = point.controller.ofc().cost;
    const core::CostWeights default_cost;
    if (!same_bits(cost.cog_lower, default_cost.cog_lower)) {
      constants["cost_cog_lower"] = cost.cog_lower;
    }
    if (!same_bits(cost.cog_upper, default_cost.cog_upper)) {
      constants["cost_cog_upper"] = cost.cog_upper;
    }
  }
  return constants;
}

class Reader {
 public:
  std::vector<SpecError> errors;

  bool is_number(const json& value, const std::string& pointer) {
    if (value.is_number()) return true;
    errors.push_back({pointer, show_name(pointer) + " = " + detail::show(value) +
                                   ": must be a number (got " + detail::type_name(value) + ")"});
    return false;
  }
  void unknown(const std::string& pointer) {
    errors.push_back({pointer, "unknown field \"" + show_name(pointer) + "\" in a point"});
  }
  template <typename Fields>
  void read_object(const json& object, const std::string& pointer, Fields&& assign) {
    if (!object.is_object()) {
      errors.push_back({pointer, "must be an object (got " + detail::type_name(object) + ")"});
      return;
    }
    for (const auto& [key, value] : object.items()) {
      const std::string child = detail::pointer_child(pointer, key);
      if (!assign(key, value, child)) unknown(child);
    }
  }

 private:
  static std::string show_name(const std::string& pointer) {
    return pointer.substr(pointer.rfind('/') + 1);
  }
};

void read_constants(const json& constants, core::PointSpec& point, Reader& reader) {
  reader.read_object(
      constants, "/constants",
      [&](const std::string& key, const json& value, const std::string& pointer) {
        if (key == "sdp") {
          reader.read_object(value, pointer,
                             [&](const std::string& field, const json& v, const std::string& p) {
#define X(name)                                                         \
  if (field == #name) {                                                 \
    if (reader.is_number(v, p)) point.model.sdp.name = v.get<double>(); \
    return true;                                                        \
  }
                               BIKEOFC_SDP_GEOMETRY_FIELDS(X)
#undef X
                               return false;
                             });
          return true;
        }
        if (key == "bdp") {
          reader.read_object(
              value, pointer, [&](const std::string& field, const json& v, const std::string& p) {
                if (field == "bicycle") {
                  reader.read_object(
                      v, p, [&](const std::string& name_in, const json& vv, const std::string& pp) {
#define X(name)                                                                    \
  if (name_in == #name) {                                                          \
    if (reader.is_number(vv, pp)) point.model.bdp.bicycle.name = vv.get<double>(); \
    return true;                                                                   \
  }
                        BIKEOFC_BENCHMARK_FIELDS(X)
#undef X
                        return false;
                      });
                  return true;
                }
#define X(name)                                                         \
  if (field == #name) {                                                 \
    if (reader.is_number(v, p)) point.model.bdp.name = v.get<double>(); \
    return true;                                                        \
  }
                BIKEOFC_BDP_GEOMETRY_FIELDS(X)
#undef X
                return false;
              });
          return true;
        }
        if (key == "cost_cog_lower" || key == "cost_cog_upper") {
          if (point.controller.kind() != core::ControllerKind::ofc) {
            reader.errors.push_back({pointer, key + ": a constant of the OFC's cost, and this "
                                                    "point's controller is not \"ofc\""});
          } else if (reader.is_number(value, pointer)) {
            core::CostWeights& cost = point.controller.ofc().cost;
            (key == "cost_cog_lower" ? cost.cog_lower : cost.cog_upper) = value.get<double>();
          }
          return true;
        }
        return false;
      });
}

}  // namespace

nlohmann::json point_to_json(const core::PointSpec& point) {
  json out = json::object();
  // Every registry entry the point has but the shorthands (the three noise_* say "noise"
  // exactly, and the thirteen rider values "subject").
  for (const Parameter& parameter : core::parameters()) {
    if (parameter.shorthand || !parameter.applies_to(point)) continue;
    json& value = out[std::string(parameter.name)];
    switch (parameter.type) {
      case ParameterType::number:
        value = parameter.get_number(point);
        break;
      case ParameterType::integer:
        value = static_cast<std::int64_t>(parameter.get_number(point));
        break;
      case ParameterType::choice:
        value = parameter.get_choice(point);
        break;
    }
  }
  json constants = constants_json(point);
  if (!constants.empty()) out["constants"] = std::move(constants);
  return out;
}

core::PointSpec point_from_json(const nlohmann::json& json_point) {
  // The same rules as a spec's parameters: an experiment document with this point as its
  // parameters, parsed by parse_experiment, would be accepted.
  Reader reader;
  core::PointSpec point;
  if (!json_point.is_object()) {
    throw SpecInvalid(
        {{"", "a point must be a JSON object (got " + detail::type_name(json_point) + ")"}});
  }
  // Trial fields and parameters are checked by parsing them as a one-point experiment, so
  // that ranges, types and the delay rule are the spec's, in one place.
  json experiment = {{"name", "point"}, {"model", "sdp"}, {"trials", 1}};
  json parameters = json::object();
  for (const auto& [key, value] : json_point.items()) {
    if (key == "constants") continue;
    const Parameter* parameter = core::find_parameter(key);
    if (parameter != nullptr && !parameter->sweepable) {
      experiment[key] = value;
    } else if (parameter != nullptr) {
      parameters[key] = value;
    } else {
      reader.unknown(detail::pointer_child("", key));
    }
  }
  experiment["parameters"] = parameters;
  try {
    point = parse_experiment(experiment).point(0).point;
  } catch (const SpecInvalid& invalid) {
    for (auto error : invalid.errors()) {
      // "/parameters/x" of the wrapper is "/x" of the point.
      if (error.pointer.starts_with("/parameters/")) {
        error.pointer = error.pointer.substr(std::string("/parameters").size());
      }
      reader.errors.push_back(std::move(error));
    }
  }
  if (auto constants = json_point.find("constants"); constants != json_point.end()) {
    read_constants(*constants, point, reader);
  }
  if (!reader.errors.empty()) throw SpecInvalid(std::move(reader.errors));
  return point;
}

}  // namespace bikeofc::spec
