// `bikeofc conventions`: every modelling convention of the registry (core::conventions()),
// with its choices, default and the reading each encodes, as a user reads them.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "cli_process.hpp"

namespace {

TEST(Conventions, JsonListsEveryConventionWithItsChoicesExplained) {
  const Output out = run_bikeofc("conventions --format json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  const nlohmann::json all = nlohmann::json::parse(out.text);
  std::set<std::string> names;
  for (const nlohmann::json& c : all) {
    const std::string name = c["name"];
    names.insert(name);
    const std::string text =
        c["help"].get<std::string>() + " " + c["convention"].get<std::string>();
    // The default is a choice, every choice is explained by name, and the text points to
    // the document that derives it.
    bool default_is_a_choice = false;
    for (const nlohmann::json& choice : c["choices"]) {
      default_is_a_choice = default_is_a_choice || choice == c["default"];
      std::string quoted = "\"";  // (built by appending: GCC 12 misreads "x" + s, -Wrestrict)
      quoted += choice.get<std::string>();
      quoted += '"';
      EXPECT_NE(text.find(quoted), std::string::npos) << name << " does not explain " << choice;
    }
    EXPECT_TRUE(default_is_a_choice) << name;
    EXPECT_NE(c["convention"].get<std::string>().find(".md"), std::string::npos) << name;
  }
  EXPECT_EQ(names, (std::set<std::string>{"damping", "hip_torque", "slip_angle", "kalman",
                                          "noise_model", "delay_compensation"}));
}

TEST(Conventions, TableNamesEachWithItsDefault) {
  const Output out = run_bikeofc("conventions");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  EXPECT_NE(out.text.find("damping: literal | critical (default literal)"), std::string::npos)
      << out.text;
  EXPECT_NE(out.text.find("delay_compensation: naive | predictive | predictive_printed | "
                          "predictive_from_measurement (default naive, controller ofc only)"),
            std::string::npos)
      << out.text;
}

}  // namespace
