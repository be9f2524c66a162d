// The shipped JSON Schema and example specs agree with the C++ parser.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kSchemas = BIKEOFC_SCHEMAS_DIR;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

json schema() { return json::parse(read_text(kSchemas / "experiment.schema.json")); }

std::set<std::string> keys(const json& object) {
  std::set<std::string> out;
  for (const auto& [key, value] : object.items()) out.insert(key);
  return out;
}

TEST(ShippedExamples, EveryExampleSpecIsAcceptedByTheParser) {
  int count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kSchemas / "examples")) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    EXPECT_NO_THROW({
      try {
        parse_spec_text(read_text(entry.path()));
      } catch (const SpecInvalid& invalid) {
        ADD_FAILURE() << entry.path() << ":\n" << invalid.what();
        throw;
      }
    }) << entry.path();
  }
  EXPECT_GE(count, 3);
}

TEST(ShippedExamples, HaveTheDocumentedShapes) {
  const auto window = parse_spec_text(read_text(kSchemas / "examples/speed-window.json")).at(0);
  EXPECT_EQ(window.point_count(), 13);
  EXPECT_EQ(window.computation, Computation{TrialsComputation{100}});
  const auto quick = parse_spec_text(read_text(kSchemas / "examples/quick.json")).at(0);
  EXPECT_EQ(quick.point_count(), 3);
  EXPECT_EQ(quick.computation, Computation{TrialsComputation{8}});
  EXPECT_EQ(quick.point(0).point.trial.duration, 10.0);
  const auto noise = parse_spec_text(read_text(kSchemas / "examples/noise-sweep.json")).at(0);
  EXPECT_EQ(noise.point_count(), 11);
  EXPECT_EQ(noise.computation, Computation{TrialsComputation{20}});
  EXPECT_EQ(noise.point(0).point.controller.noise.sensor, 0.001);
  EXPECT_EQ(noise.point(noise.point_count() - 1).point.controller.noise.sensor, 0.05);
}

TEST(ExperimentSchema, IsDraft202012AndListsTheParsersTopLevelFields) {
  const json s = schema();
  EXPECT_EQ(s.at("$schema"), "https://json-schema.org/draft/2020-12/schema");
  const json& experiment = s.at("$defs").at("experiment");
  std::set<std::string> parser(top_level_fields().begin(), top_level_fields().end());
  parser.insert("$schema");  // the editor's hint: accepted where a document starts, then ignored
  EXPECT_EQ(keys(experiment.at("properties")), parser);
  // "trials" is required too, unless the experiment is a stability one (then it is 1 or absent)
  // or a threshold or boundary one (then it is absent, and "threshold" or "boundary" is
  // required).
  EXPECT_EQ(experiment.at("required"), json({"name", "model"}));
  const json& condition = experiment.at("allOf").at(0);
  json without_trial_count = json::array();  // stability, threshold, boundary
  for_each_kind([&]<class K>(std::type_identity<K>) {
    if (!detail::SpecKind<K>::kHasTrialCount) without_trial_count.push_back(K::kName);
  });
  EXPECT_EQ(condition.at("if").at("properties").at("kind").at("enum"), without_trial_count);
  EXPECT_EQ(condition.at("then").at("properties").at("trials").at("const"), 1);
  EXPECT_EQ(condition.at("else").at("required"), json({"trials"}));
  const json& threshold = experiment.at("allOf").at(1);
  EXPECT_EQ(threshold.at("if").at("properties").at("kind").at("const"), "threshold");
  EXPECT_EQ(threshold.at("then").at("required"), json({"threshold"}));
  EXPECT_EQ(threshold.at("then").at("not").at("required"), json({"trials"}));
  EXPECT_EQ(threshold.at("else").at("not").at("required"), json({"threshold"}));
  const json& boundary = experiment.at("allOf").at(2);
  EXPECT_EQ(boundary.at("if").at("properties").at("kind").at("const"), "boundary");
  EXPECT_EQ(boundary.at("then").at("required"), json({"boundary"}));
  EXPECT_EQ(boundary.at("then").at("not").at("required"), json({"trials"}));
  EXPECT_EQ(boundary.at("else").at("not").at("required"), json({"boundary"}));
  EXPECT_FALSE(experiment.at("additionalProperties").get<bool>());
}

TEST(ExperimentSchema, ListsThePointParametersOfTheParser) {
  const json s = schema();
  const std::set<std::string> parser(point_parameter_names().begin(),
                                     point_parameter_names().end());
  EXPECT_EQ(keys(s.at("$defs").at("parameters").at("properties")), parser);
  EXPECT_EQ(keys(s.at("$defs").at("values")), parser);
  EXPECT_EQ(keys(s.at("$defs").at("axes")), parser);
}

TEST(ExperimentSchema, EveryFieldHasADescription) {
  const json s = schema();
  for (const auto& [name, field] : s.at("$defs").at("experiment").at("properties").items()) {
    if (field.contains("$ref")) continue;
    EXPECT_TRUE(field.contains("description")) << name;
  }
  for (const auto& [name, field] : s.at("$defs").at("values").items()) {
    EXPECT_TRUE(field.contains("description")) << name;
  }
}

// A one-parameter experiment; a parameter of one controller's law comes with that controller.
json with_parameter(const std::string& name, const json& value) {
  json parameters = {{name, value}};
  const core::Parameter* parameter = core::find_parameter(name);
  if (parameter != nullptr && parameter->controller_only && name != "controller")
    parameters["controller"] = core::to_string(*parameter->controller_only);
  return {{"name", "x"}, {"model", "sdp"}, {"trials", 1}, {"parameters", parameters}};
}
bool accepted(const json& document) {
  try {
    parse_experiment(document);
    return true;
  } catch (const SpecInvalid&) {
    return false;
  }
}

// The schema's bounds and the parser's agree: a bound the schema includes is accepted, the
// next double beyond it refused; an excluded bound is refused.
TEST(ExperimentSchema, ParameterBoundsMatchTheParsersRanges) {
  const json s = schema();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const auto& [name, value] : s.at("$defs").at("values").items()) {
    if (value.at("type") == "string") {
      for (const auto& choice : value.at("enum"))
        EXPECT_TRUE(accepted(with_parameter(name, choice))) << name;
      EXPECT_FALSE(accepted(with_parameter(name, "no-such-option"))) << name;
      continue;
    }
    const bool only_zero = value.contains("const");
    if (value.contains("minimum")) {
      const double low = value.at("minimum");
      EXPECT_TRUE(accepted(with_parameter(name, low))) << name;
      EXPECT_FALSE(accepted(with_parameter(name, std::nextafter(low, -kInf)))) << name;
    }
    if (value.contains("exclusiveMinimum")) {
      const double low = value.at("exclusiveMinimum");
      EXPECT_FALSE(accepted(with_parameter(name, low))) << name;
      if (!only_zero) {
        EXPECT_TRUE(accepted(with_parameter(name, std::nextafter(low, kInf)))) << name;
      }
    }
    if (value.contains("maximum")) {
      const double high = value.at("maximum");
      EXPECT_EQ(accepted(with_parameter(name, high)), !only_zero) << name;
      EXPECT_FALSE(accepted(with_parameter(name, std::nextafter(high, kInf)))) << name;
    }
    if (only_zero) {
      EXPECT_TRUE(accepted(with_parameter(name, 0))) << name;
    }
  }
}

}  // namespace
}  // namespace bikeofc::spec
