// Writes schemas/experiment.schema.json from core's parameter registry and the spec's own
// fields and limits, so that the schema cannot drift from the parser.
//
//   generate_experiment_schema OUTPUT          writes the schema to OUTPUT
//   generate_experiment_schema --check FILE    exits 1 (saying how to fix it) unless FILE
//                                              holds exactly what would be written

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "bikeofc/core/number_text.hpp"
#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/spec/experiment_spec.hpp"

namespace {

using bikeofc::core::Parameter;
using bikeofc::core::ParameterType;
using bikeofc::core::with_thousands;
using json = nlohmann::ordered_json;

// An integral bound as an integer (10000, not 10000.0), as a person would write it.
json number(double value) {
  if (value == std::floor(value) && std::fabs(value) < 1e15)
    return static_cast<std::int64_t>(value);
  return value;
}

// Calls visit.template operator()<Kind, Spec>(index) for each kind, in the kinds' order, with
// Spec its spec (bikeofc/spec/spec_kind.hpp): the schema's kind-specific parts are the kinds'.
template <class Visitor>
void for_each_kind_spec(Visitor&& visit) {
  std::size_t index = 0;
  bikeofc::spec::for_each_kind([&]<class Kind>(std::type_identity<Kind>) {
    visit.template operator()<Kind, bikeofc::spec::detail::SpecKind<Kind>>(index++);
  });
}

// The JSON Schema of one value of a parameter, with its help, range or choices and default.
json value_schema(const Parameter& parameter) {
  const bikeofc::core::PointSpec defaults = parameter.default_point();
  json out;
  out["description"] = parameter.help;
  switch (parameter.type) {
    case ParameterType::choice: {
      out["type"] = "string";
      json names = json::array();
      for (auto name : parameter.choices) names.push_back(name);
      out["enum"] = names;
      out["default"] = parameter.get_choice(defaults);
      return out;
    }
    case ParameterType::integer:
      out["type"] = "integer";
      break;
    case ParameterType::number:
      out["type"] = "number";
      break;
  }
  out[parameter.range.low_open ? "exclusiveMinimum" : "minimum"] = number(parameter.range.low);
  out[parameter.range.high_open ? "exclusiveMaximum" : "maximum"] = number(parameter.range.high);
  out["default"] = parameter.type == ParameterType::integer
                       ? json(static_cast<std::int64_t>(parameter.get_number(defaults)))
                       : number(parameter.get_number(defaults));
  return out;
}

// "$schema": the schema an editor validates the file against; the parser ignores it.
json schema_reference() {
  return {{"type", "string"},
          {"description",
           "The JSON Schema this file follows, for editors (e.g. "
           "\"schemas/experiment.schema.json\"); ignored by bikeofc, and not part of the stored "
           "spec or its hash."}};
}

// {"$ref": "#/$defs/<where>/<name>"}, or "#/$defs/<name>" for an empty `where`.
json reference(const std::string& where, std::string_view name) {
  json out;
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string.
  std::string target = "#/$defs/";
  if (!where.empty()) target.append(where).append("/");
  out["$ref"] = target.append(name);
  return out;
}

json generator(const std::string& key, const std::string& description, std::string_view name) {
  json arguments;
  arguments["description"] = description;
  arguments["type"] = "array";
  arguments["prefixItems"] =
      json::array({reference("values", name), reference("values", name), reference("", "count")});
  arguments["minItems"] = 3;
  arguments["maxItems"] = 3;
  json out;
  out["type"] = "object";
  out["additionalProperties"] = false;
  out["required"] = json::array({key});
  out["properties"][key] = arguments;
  return out;
}

json axis_schema(const Parameter& parameter) {
  json list;
  list["type"] = "array";
  list["minItems"] = 1;
  list["items"] = reference("values", parameter.name);
  json out;
  if (!parameter.is_numeric()) {
    out["description"] =
        std::string("Sweep axis over ").append(parameter.name).append(": a list of its values.");
    for (auto& [key, value] : list.items()) out[key] = value;
    return out;
  }
  list["description"] = "The values, in order.";
  out["description"] = std::string("Sweep axis over ").append(parameter.name).append(".");
  out["oneOf"] = json::array(
      {list,
       generator("linspace",
                 "[a, b, n]: n values a + i (b - a) / (n - 1), i = 0..n-1; the first is exactly a, "
                 "the last exactly b; "
                 "n = 1 gives [a].",
                 parameter.name),
       generator("logspace",
                 "[a, b, n]: n values geometric from the VALUE a to the VALUE b (not from 10^a to "
                 "10^b as numpy's "
                 "logspace): a (b / a)^(i / (n - 1)); a, b > 0; ends exactly on a and b.",
                 parameter.name)});
  return out;
}

json experiment_schema() {
  const bikeofc::spec::SpecLimits limits;
  json values = json::object();
  json parameters = json::object();
  json axes = json::object();
  json top_level = json::object();
  for (const Parameter& parameter : bikeofc::core::parameters()) {
    if (!parameter.sweepable) {
      top_level[std::string(parameter.name)] = value_schema(parameter);
      continue;
    }
    values[std::string(parameter.name)] = value_schema(parameter);
    parameters[std::string(parameter.name)] = reference("values", parameter.name);
    axes[std::string(parameter.name)] = axis_schema(parameter);
  }

  json properties;
  properties["name"] = {{"description",
                         "A short name for listings (not necessarily unique): 1 to 200 characters "
                         "(code points, not bytes), no control "
                         "characters."},
                        {"type", "string"},
                        {"minLength", 1},
                        {"maxLength", 200},
                        {"pattern", "^[^\\u0000-\\u001f\\u007f-\\u009f]*$"}};
  properties["description"] = {
      {"description",
       "Free text; stored with the spec. No control characters other than tab and newlines."},
      {"type", "string"},
      {"pattern", "^[^\\u0000-\\u0008\\u000b\\u000c\\u000e-\\u001f\\u007f-\\u009f]*$"}};
  for (auto& [key, value] : top_level.items()) properties[key] = value;
  properties["trials"] = {
      {"description",
       "Trials per sweep point; each has its own noise stream from (seed, point, trial)."},
      {"type", "integer"},
      {"minimum", 1},
      {"maximum", 100000}};
  properties["seed"] = {
      {"description",
       "Experiment seed; a trial's noise depends only on (seed, point index, trial index)."},
      {"type", "integer"},
      {"minimum", 0},
      {"maximum", std::numeric_limits<std::int64_t>::max()},
      {"default", 1}};
  properties["job_size"] = {
      {"description", "Trials per job sent to a worker; default chosen by the coordinator."},
      {"type", "integer"},
      {"minimum", 1},
      {"maximum", 100000}};
  properties["parameters"] = reference("", "parameters");
  properties["sweep"] = reference("", "sweep");
  properties["combine"] = {{"description",
                            "How several axes combine: \"grid\" the cartesian product (the first "
                            "axis varies slowest), \"zip\" the i-th "
                            "values of all axes together (all axes must have the same length)."},
                           {"type", "string"},
                           {"enum", json::array({"grid", "zip"})},
                           {"default", "grid"}};
  json kinds = json::array();
  for (const std::string_view kind : bikeofc::spec::kind_names()) kinds.push_back(kind);
  // Each kind says what it computes: the default kind first, then the others, "or" between.
  std::string kind_description = "What is computed at each sweep point: ";
  for_each_kind_spec([&]<class Kind, class Spec>(std::size_t index) {
    if (index > 1) kind_description += " or ";
    kind_description.append("\"")
        .append(Kind::kName)
        .append("\" (")
        .append(Spec::kSchemaDescription)
        .append(index == 0 ? "), " : ")");
  });
  kind_description += ".";
  properties["kind"] = {{"description", kind_description},
                        {"type", "string"},
                        {"enum", kinds},
                        {"default", "trials"}};
  json stores = json::array();
  for (const std::string_view store : bikeofc::spec::store_names()) stores.push_back(store);
  properties["store"] = {
      {"description",
       "What a trials experiment stores: \"trials\" a row per trial (the default), "
       "\"summary\" per point each block of 64 trials as sufficient statistics (counts, "
       "outcome bitmaps, each measure's count, mean, sum of squares, min and max: "
       "core/trial_summary.hpp), for sweeps too large for a row per trial. Only \"trials\" "
       "for the other kinds."},
      {"type", "string"},
      {"enum", stores},
      {"default", "trials"}};
  // Each kind's own object ("threshold", "boundary"), in $defs.
  for_each_kind_spec([&]<class Kind, class Spec>(std::size_t) {
    for (const std::string_view field : Spec::kFields)
      properties[std::string(field)] = reference("", field);
  });
  properties["$schema"] = schema_reference();

  json experiment;
  experiment["type"] = "object";
  experiment["description"] =
      "One experiment: a model, its options, trials per sweep point and the sweep. Every field is "
      "checked by the C++ "
      "parser (spec/), which reports each error with the JSON pointer of the field.";
  experiment["additionalProperties"] = false;
  experiment["required"] = json::array({"name", "model"});
  experiment["properties"] = properties;
  // "trials" is required unless the experiment's kind has no trial count (then it is 1 or
  // absent), and a kind's own object is required of its experiments ("trials" then absent)
  // and of no other.
  json without_trials = json::array();
  for_each_kind_spec([&]<class Kind, class Spec>(std::size_t) {
    if (!Spec::kHasTrialCount) without_trials.push_back(std::string(Kind::kName));
  });
  json condition;
  condition["if"]["properties"]["kind"]["enum"] = without_trials;
  condition["if"]["required"] = json::array({"kind"});
  condition["then"]["properties"]["trials"]["const"] = 1;
  condition["else"]["required"] = json::array({"trials"});
  experiment["allOf"] = json::array({condition});
  for_each_kind_spec([&]<class Kind, class Spec>(std::size_t) {
    for (const std::string_view field : Spec::kFields) {
      json object_condition;
      object_condition["if"]["properties"]["kind"]["const"] = std::string(Kind::kName);
      object_condition["if"]["required"] = json::array({"kind"});
      object_condition["then"]["required"] = json::array({std::string(field)});
      object_condition["then"]["not"]["required"] = json::array({"trials"});
      object_condition["else"]["not"]["required"] = json::array({std::string(field)});
      experiment["allOf"].push_back(object_condition);
    }
  });

  json sweep;
  sweep["description"] =
      "The sweep axes by point parameter name. As an object, axes are combined in the order of "
      "their names sorted (a "
      "JSON object has no order that survives parsing); for an explicit order give an array of "
      "one-axis objects, e.g. "
      "[{\"noise\": [0.01, 0.02]}, {\"speed_fraction\": {\"linspace\": [0.9, 1.1, 13]}}], the "
      "first varying slowest "
      "in a grid. No sweep (or an empty one) is a single point.";
  json sweep_properties = json::object();
  for (auto& [key, value] : axes.items()) sweep_properties[key] = reference("axes", key);
  json by_name;
  by_name["type"] = "object";
  by_name["additionalProperties"] = false;
  by_name["properties"] = sweep_properties;
  json one_axis;
  one_axis["type"] = "object";
  one_axis["minProperties"] = 1;
  one_axis["maxProperties"] = 1;
  one_axis["additionalProperties"] = false;
  one_axis["properties"] = sweep_properties;
  json in_order;
  in_order["type"] = "array";
  in_order["items"] = one_axis;
  sweep["oneOf"] = json::array({by_name, in_order});

  json schema;
  schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  schema["$id"] = "https://github.com/bikeofc/bikeofc/schemas/experiment.schema.json";
  schema["title"] = "bikeofc experiment spec";
  std::string description =
      "A spec file holds one experiment object, or {\"experiments\": [...]} with several. "
      "Generated from the "
      "parameter registry (core/src/parameter_registry.cpp) by "
      "spec/tools/generate_experiment_schema.cpp: do not "
      "edit. Limits checked beyond this schema (defaults; configurable in the coordinator, "
      "spec::SpecLimits): a text "
      "of at most ";
  description.append(std::to_string(limits.max_spec_bytes / (1024 * 1024)))
      .append(" MiB (max_spec_bytes) nested at most ")
      .append(std::to_string(limits.max_nesting_depth))
      .append(" levels deep (max_nesting_depth), at most ")
      .append(with_thousands(limits.max_experiments))
      .append(" experiments per file (max_experiments), at most ")
      .append(with_thousands(limits.max_points))
      .append(" points (max_points) and ")
      .append(with_thousands(limits.max_results_per_experiment))
      .append(
          " results (points x trials, or points analysed: max_results_per_experiment) per "
          "experiment, and ")
      .append(with_thousands(limits.max_results_per_submission))
      .append(
          " results per file (max_results_per_submission). Keys appear once per object; numbers "
          "are "
          "finite; a name may "
          "be in \"parameters\" or be a sweep axis, not both.");
  schema["description"] = description;
  json experiments_list;
  experiments_list["type"] = "array";
  experiments_list["minItems"] = 1;
  experiments_list["items"] = reference("", "experiment");
  json several;
  several["type"] = "object";
  several["description"] =
      "Several experiments in one file; error pointers are then /experiments/N/...";
  several["additionalProperties"] = false;
  several["required"] = json::array({"experiments"});
  several["properties"]["experiments"] = experiments_list;
  several["properties"]["$schema"] = schema_reference();
  schema["oneOf"] = json::array({reference("", "experiment"), several});
  json parameters_schema;
  parameters_schema["description"] =
      "Base values of the point parameters, applied to every sweep point (defaults are "
      "MODEL.md's).";
  parameters_schema["type"] = "object";
  parameters_schema["additionalProperties"] = false;
  parameters_schema["properties"] = parameters;
  schema["$defs"]["experiment"] = experiment;
  schema["$defs"]["parameters"] = parameters_schema;
  schema["$defs"]["sweep"] = sweep;
  schema["$defs"]["count"] = {{"description", "Number of values n of a linspace or logspace."},
                              {"type", "integer"},
                              {"minimum", 1},
                              {"maximum", limits.max_points}};
  for_each_kind_spec([&]<class Kind, class Spec>(std::size_t) {
    if constexpr (requires { Spec::object_schema(); }) {
      for (const std::string_view field : Spec::kFields)
        schema["$defs"][std::string(field)] = json::parse(Spec::object_schema().dump());
    }
  });
  schema["$defs"]["values"] = values;
  schema["$defs"]["axes"] = axes;
  return schema;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string text = experiment_schema().dump(2) + "\n";
  if (argc == 3 && std::string(argv[1]) == "--check") {
    std::ifstream in(argv[2], std::ios::binary);
    std::stringstream committed;
    committed << in.rdbuf();
    if (committed.str() == text) return 0;
    std::cerr << argv[2] << " differs from what the parameter registry gives; regenerate it with\n"
              << "  cmake --build build --target experiment_schema\nand commit the result.\n";
    return 1;
  }
  if (argc != 2) {
    std::cerr << "usage: generate_experiment_schema OUTPUT | --check FILE\n";
    return 2;
  }
  std::ofstream out(argv[1], std::ios::binary);
  out << text;
  return out ? 0 : 1;
}
