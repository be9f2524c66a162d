// The boundary object of a boundary experiment (boundary_object.hpp).

#include "boundary/spec/boundary_object.hpp"

#include "bikeofc/core/check.hpp"
#include "field_reader.hpp"
#include "parameters.hpp"

namespace bikeofc::spec::detail {
namespace {

using nlohmann::json;

constexpr std::int64_t kMaxCoarsePoints = 1025;
constexpr std::int64_t kMaxLevels = 10;
const analysis::BoundaryTracingSettings kDefaults{.coarse_points = 17, .levels = 3};

const std::vector<std::string_view> kBoundaryFields = {"x", "y", "coarse_points", "levels"};
const std::vector<std::string_view> kAxisFields = {"parameter", "range"};

struct PlaneAxis {
  std::string parameter;
  analysis::PlaneRange range;
};

// {"parameter": NAME, "range": [low, high]}: a numeric point parameter, both ends in its range.
std::optional<PlaneAxis> parse_plane_axis(const json& value, const std::string& pointer,
                                          Reader& read) {
  if (!value.is_object()) {
    read.add(pointer,
             "axis = " + show(value) + ": must be {\"parameter\": NAME, \"range\": [low, high]}");
    return std::nullopt;
  }
  read.unknown_keys(value, pointer, "field of the axis", kAxisFields);
  PlaneAxis axis;
  const Parameter* parameter = nullptr;
  if (!value.contains("parameter")) {
    read.add(pointer_child(pointer, "parameter"), missing_field_message("parameter"));
  } else {
    std::vector<std::string_view> numeric;
    for (const std::string_view candidate : point_parameter_names_view())
      if (find_point_parameter(candidate)->type == ParameterType::number)
        numeric.push_back(candidate);
    if (auto chosen = read.choice(value.at("parameter"), pointer_child(pointer, "parameter"),
                                  "parameter", numeric)) {
      parameter = find_point_parameter(*chosen);
      axis.parameter = *chosen;
    }
  }
  const std::string range_pointer = pointer_child(pointer, "range");
  if (!value.contains("range")) {
    read.add(range_pointer, missing_field_message("range"));
    return std::nullopt;
  }
  const json& range = value.at("range");
  if (!range.is_array() || range.size() != 2) {
    read.add(range_pointer,
             "range = " + show(range) + ": must be [low, high], the axis's two ends");
    return std::nullopt;
  }
  if (parameter == nullptr) return std::nullopt;
  bool ok = true;
  for (std::size_t i = 0; i < 2; ++i) {
    const json& end = range[i];
    if (!end.is_number() || !parameter->range.contains(end.get<double>())) {
      read.add(pointer_child(range_pointer, i), axis.parameter + " = " + show(end) +
                                                    ": must be a number in " +
                                                    parameter->range.describe());
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  axis.range = {range[0].get<double>(), range[1].get<double>()};
  if (!(axis.range.high > axis.range.low)) {
    read.add(range_pointer, "range = " + show(range) + ": must have low < high");
    return std::nullopt;
  }
  return axis;
}

}  // namespace

const std::vector<std::string_view>& boundary_fields() { return kBoundaryFields; }

std::optional<BoundaryComputation> parse_boundary(const json& value, const std::string& pointer,
                                                  std::vector<SpecError>& errors) {
  const std::size_t errors_before = errors.size();
  Reader read(pointer, errors);
  if (!value.is_object()) {
    read.add(pointer, "boundary = " + show(value) + ": must be an object with \"x\" and \"y\"");
    return std::nullopt;
  }
  read.unknown_keys(value, pointer, "field of the boundary", kBoundaryFields);
  BoundaryComputation boundary;
  boundary.settings = kDefaults;
  std::optional<PlaneAxis> x, y;
  for (const auto& [key, axis] : {std::pair{"x", &x}, std::pair{"y", &y}}) {
    if (!value.contains(key)) {
      read.add(read.at(key), missing_field_message(key));
    } else {
      *axis = parse_plane_axis(value.at(key), read.at(key), read);
    }
  }
  if (x && y && x->parameter == y->parameter) {
    read.add(pointer_child(read.at("y"), "parameter"),
             "parameter = \"" + y->parameter + "\": x and y must be two different parameters");
  }
  if (x && y) {
    boundary.x = x->parameter;
    boundary.x_range = x->range;
    boundary.y = y->parameter;
    boundary.y_range = y->range;
  }
  bool settings_ok = true;
  if (value.contains("coarse_points")) {
    const auto v = read.integer(value.at("coarse_points"), read.at("coarse_points"),
                                "coarse_points", 2, kMaxCoarsePoints);
    if (v) boundary.settings.coarse_points = static_cast<int>(*v);
    settings_ok = settings_ok && v.has_value();
  }
  if (value.contains("levels")) {
    const auto v = read.integer(value.at("levels"), read.at("levels"), "levels", 0, kMaxLevels);
    if (v) boundary.settings.levels = static_cast<int>(*v);
    settings_ok = settings_ok && v.has_value();
  }
  if (settings_ok) {
    const long lattice =
        static_cast<long>(boundary.settings.coarse_points - 1) * (1L << boundary.settings.levels) +
        1;
    if (lattice > analysis::kMaxBoundaryLatticePoints) {
      read.add(read.at("levels"),
               "(coarse_points - 1) * 2^levels + 1 = " + std::to_string(lattice) +
                   " lattice points per axis: at most " +
                   std::to_string(analysis::kMaxBoundaryLatticePoints) +
                   " (fewer coarse points or levels)");
    }
  }
  if (errors.size() != errors_before) return std::nullopt;
  return boundary;
}

}  // namespace bikeofc::spec::detail

namespace bikeofc::spec {

nlohmann::json detail::SpecKind<BoundaryComputation>::object_schema() {
  using nlohmann::json;
  const json axis = {
      {"description", "A numeric point parameter and its range, low < high."},
      {"type", "object"},
      {"additionalProperties", false},
      {"required", {"parameter", "range"}},
      {"properties",
       {{"parameter", {{"type", "string"}}},
        {"range",
         {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", 2}, {"maxItems", 2}}}}}};
  json properties;
  properties["x"] = axis;
  properties["x"]["description"] = "The plane's first axis (slower in the sweep).";
  properties["y"] = axis;
  properties["y"]["description"] = "The plane's second axis (fastest in the sweep).";
  properties["coarse_points"] = {{"description", "Points per axis of the coarse grid."},
                                 {"type", "integer"},
                                 {"minimum", 2},
                                 {"maximum", detail::kMaxCoarsePoints},
                                 {"default", detail::kDefaults.coarse_points}};
  properties["levels"] = {
      {"description",
       "Halvings of the coarse spacing near the boundary; the finest lattice has "
       "(coarse_points - 1) 2^levels + 1 <= 2049 points per axis."},
      {"type", "integer"},
      {"minimum", 0},
      {"maximum", detail::kMaxLevels},
      {"default", detail::kDefaults.levels}};
  for (const std::string_view field : detail::kBoundaryFields)
    BIKEOFC_CHECK(properties.contains(field), "no schema for boundary." + std::string(field));
  BIKEOFC_CHECK(properties.size() == detail::kBoundaryFields.size(),
                "the boundary schema lists a field the parser does not read");
  return {{"description",
           "A boundary experiment's plane and resolution (docs/ADAPTIVE.md): the stable "
           "region's boundary traced on the spectral abscissa."},
          {"type", "object"},
          {"additionalProperties", false},
          {"required", {"x", "y"}},
          {"properties", properties}};
}

}  // namespace bikeofc::spec
