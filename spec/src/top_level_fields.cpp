// The top-level fields of an experiment that are its own (experiment_sections.hpp): which keys
// it may have, its name, and how it runs (seed, job size, description, combine).

#include <algorithm>

#include "experiment_sections.hpp"

namespace bikeofc::spec {
namespace detail {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxNameLength = 200;  // characters (code points), not bytes
constexpr std::size_t kMaxDescriptionLength = 10'000;

// The top-level fields of an experiment: its own, each kind's own objects after "kind"
// (SpecKind<K>::kFields: "threshold", "boundary"), then the registry's fields that are the
// same for all its points (model, duration, dt, integrator, substeps, rtol, atol).
const std::vector<std::string_view> kTopLevelFields = [] {
  std::vector<std::string_view> fields = {"name",        "trials",   "seed",
                                          "parameters",  "sweep",    "combine",
                                          "description", "job_size", "kind"};
  for_each_kind([&]<class Kind>(std::type_identity<Kind>) {
    fields.insert(fields.end(), SpecKind<Kind>::kFields.begin(), SpecKind<Kind>::kFields.end());
  });
  fields.push_back("store");
  for (const Parameter& parameter : core::parameters()) {
    if (!parameter.sweepable) fields.push_back(parameter.name);
  }
  return fields;
}();

}  // namespace

void check_schema_reference(const json& value, const std::string& pointer, Errors& errors) {
  if (!value.is_string())
    errors.add(pointer, "$schema = " + show(value) +
                            ": must be a string, the URI or path of the JSON Schema (it is "
                            "ignored, e.g. \"schemas/experiment.schema.json\")");
}

std::optional<std::int64_t> read_integer_field(const IntegerField& field, const json& value,
                                               const std::string& pointer, Errors& errors) {
  return read_integer(value, pointer, field.name, field.low, field.high, errors);
}

bool sets_parameter(const json& document, std::string_view name) {
  const auto parameters = document.find("parameters");
  return parameters != document.end() && parameters->is_object() && parameters->contains(name);
}

const json* ExperimentObject::require(std::string_view key) const {
  if (!document.contains(key)) {
    errors.add(at(key), missing_field_message(key));
    return nullptr;
  }
  return &document.at(std::string(key));
}

const json* ExperimentObject::optional(std::string_view key) const {
  auto it = document.find(key);
  return it == document.end() ? nullptr : &*it;
}

void check_top_level_keys(const ExperimentObject& object) {
  for (const auto& [key, value] : object.document.items()) {
    if (key == kSchemaKey) {
      check_schema_reference(value, object.at(key), object.errors);
    } else if (std::find(kTopLevelFields.begin(), kTopLevelFields.end(), key) ==
               kTopLevelFields.end()) {
      report_unknown(object.at(key), key, "field", kTopLevelFields, object.errors);
    }
  }
}

std::string read_name(const ExperimentObject& object) {
  const json* name = object.require("name");
  if (name && check_text(*name, object.at("name"), "name", kMaxNameLength, false, object.errors)) {
    return name->get<std::string>();
  }
  return "";
}

RunFields read_run_fields(const ExperimentObject& object) {
  RunFields run;
  if (const json* value = object.optional("seed")) {
    if (auto v = read_integer_field(kSeedField, *value, object.at("seed"), object.errors)) {
      run.seed = static_cast<std::uint64_t>(*v);
    }
  }
  if (const json* value = object.optional("job_size")) {
    if (auto v = read_integer_field(kJobSizeField, *value, object.at("job_size"), object.errors)) {
      run.job_size = *v;
    }
  }
  if (const json* value = object.optional("description")) {
    check_text(*value, object.at("description"), "description", kMaxDescriptionLength, true,
               object.errors);
  }
  if (const json* value = object.optional("combine")) {
    run.zip = read_choice(*value, object.at("combine"), "combine", {"grid", "zip"}, object.errors)
                  .value_or("grid") == "zip";
  }
  return run;
}

}  // namespace detail

const std::vector<std::string>& top_level_fields() {
  static const std::vector<std::string> names(detail::kTopLevelFields.begin(),
                                              detail::kTopLevelFields.end());
  return names;
}

}  // namespace bikeofc::spec
