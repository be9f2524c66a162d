// Input holes of issue 10 (item 8): duplicate keys, numbers that are not finite, dt errors
// that name delays the user never set, names counted in bytes or holding control characters.
// Each refusal is a SpecInvalid (the CLI exits 2) naming the field and what it allows.

#include <gtest/gtest.h>

#include <string>

#include "bikeofc/spec/experiment_spec.hpp"
#include "spec_errors.hpp"

namespace bikeofc::spec {
namespace {

using spec_test::describe;

using nlohmann::json;

/// The errors of parse_spec_text(text), or none.
using spec_test::errors_of_text;

const char* const kMinimal = R"("name": "m", "model": "sdp", "trials": 2)";

std::string experiment_text(const std::string& extra) {
  return std::string("{") + kMinimal + ", " + extra + "}";
}

TEST(SpecInput, DuplicateKeyIsRefusedNamingItsPointer) {
  const auto errors =
      errors_of_text(experiment_text(R"("parameters": {"noise": 0.01, "noise": 0.02})"));
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/parameters/noise");
  EXPECT_NE(errors[0].message.find("duplicate key \"noise\""), std::string::npos)
      << errors[0].message;
}

TEST(SpecInput, DuplicateKeysAreAllReportedAtOnceAlsoInAFileOfExperiments) {
  const std::string text =
      std::string(R"({"experiments": [{"name": "a", "name": "b", "model": "sdp", "trials": 1},
      {"name": "c", "model": "sdp", "trials": 1, "sweep": {"noise": [0.01], "noise": [0.02]}}]})");
  const auto errors = errors_of_text(text);
  ASSERT_EQ(errors.size(), 2u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/experiments/0/name");
  EXPECT_EQ(errors[1].pointer, "/experiments/1/sweep/noise");
}

TEST(SpecInput, SameKeyInDifferentObjectsIsNoDuplicate) {
  EXPECT_TRUE(errors_of_text(R"({"experiments": [{"name": "a", "model": "sdp", "trials": 1},
      {"name": "b", "model": "sdp", "trials": 1}]})")
                  .empty());
}

TEST(SpecInput, OverflowingNumberIsRefusedNamingTheFieldAndItsRange) {
  const auto errors = errors_of_text(experiment_text(R"("duration": 1e400)"));
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/duration");
  EXPECT_NE(errors[0].message.find("duration = 1e400: not a finite number"), std::string::npos)
      << errors[0].message;
  EXPECT_NE(errors[0].message.find("duration must be a number in (0, 3600]"), std::string::npos)
      << errors[0].message;
}

TEST(SpecInput, OverflowingNumberInAnAxisNamesTheAxisValue) {
  const auto errors =
      errors_of_text(experiment_text(R"("sweep": {"noise": {"linspace": [0.01, -1e999, 3]}})"));
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/sweep/noise/linspace/1");
  EXPECT_NE(errors[0].message.find("noise must be a number in (0, 10]"), std::string::npos)
      << errors[0].message;
}

TEST(SpecInput, OverflowingNumberIsAUserErrorSoTheCliExitsTwo) {
  EXPECT_THROW(parse_spec_text(experiment_text(R"("duration": 1e400)")), std::invalid_argument);
}

TEST(SpecInput, NanAndInfinityAreRefusedNamingTheField) {
  for (const char* value : {"NaN", "Infinity", "-Infinity", "nan", "inf"}) {
    const auto errors =
        errors_of_text(experiment_text(std::string(R"("parameters": {"speed": )") + value + "}"));
    ASSERT_EQ(errors.size(), 1u) << value << "\n" << describe(errors);
    EXPECT_EQ(errors[0].pointer, "/parameters/speed") << value;
    EXPECT_NE(errors[0].message.find("JSON has no NaN or Infinity"), std::string::npos)
        << value << ": " << errors[0].message;
    EXPECT_NE(errors[0].message.find("speed must be a number in (0, 20]"), std::string::npos)
        << value << ": " << errors[0].message;
  }
}

TEST(SpecInput, NonFiniteValueInADocumentBuiltInCodeIsRefusedAtItsField) {
  json document = json::parse(experiment_text(R"("dt": 0.01)"));
  document["dt"] = std::numeric_limits<double>::infinity();
  try {
    parse_experiment(document);
    FAIL() << "accepted";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 1u) << invalid.what();
    EXPECT_EQ(invalid.errors()[0].pointer, "/dt");
    EXPECT_NE(invalid.errors()[0].message.find("must be in (0, 0.1]"), std::string::npos)
        << invalid.what();
  }
}

TEST(SpecInput, ComputedAxisValuesOutsideTheRangeAreRefusedNamingTheAxis) {
  // kh0's range is [-1e4, 1e4]: ends beyond it give values beyond it, refused at the end.
  const auto errors =
      errors_of_text(experiment_text(R"("sweep": {"kh0": {"linspace": [-1e308, 1e308, 3]}})"));
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].pointer, "/sweep/kh0/linspace/0");
  EXPECT_NE(errors[0].message.find("must be in [-10000, 10000]"), std::string::npos)
      << errors[0].message;
}

TEST(SpecInput, SmallDtWithTheOfcIsNotRefusedForThePdRidersDefaultDelays) {
  // dt = 0.0005: subject A's tau3 = 0.2 s would be 200 intervals, but an OFC point has no rider.
  EXPECT_TRUE(errors_of_text(experiment_text(R"("duration": 1, "dt": 0.0005)")).empty());
}

TEST(SpecInput, SmallDtWithThePdRiderIsRefusedAtDtWithTheAllowedRange) {
  const auto errors = errors_of_text(
      experiment_text(R"("duration": 1, "dt": 0.0009, "parameters": {"controller": "pd_delay"})"));
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/dt");
  // tau3 = 0.2 s of subject A fits 100 intervals of 2 dt for dt > 0.2 / 201 = 0.000995...
  EXPECT_NE(errors[0].message.find("dt = 0.0009: must be in [0.0009951, 0.1] for tau3 = 0.2 s"),
            std::string::npos)
      << errors[0].message;
  EXPECT_NE(errors[0].message.find("not set in the spec"), std::string::npos) << errors[0].message;
  // The bound it states is right: its dt is accepted, one unit below is not.
  EXPECT_TRUE(
      errors_of_text(
          experiment_text(
              R"("duration": 1, "dt": 0.0009951, "parameters": {"controller": "pd_delay"})"))
          .empty());
  EXPECT_FALSE(
      errors_of_text(
          experiment_text(
              R"("duration": 1, "dt": 0.000995, "parameters": {"controller": "pd_delay"})"))
          .empty());
}

TEST(SpecInput, SmallDtForAGivenDelayIsRefusedAtTheDelayNamingBothRanges) {
  const auto errors = errors_of_text(
      experiment_text(R"("duration": 1, "dt": 0.001, "parameters": {"sensory_delay": 0.5})"));
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/parameters/sensory_delay");
  EXPECT_EQ(
      errors[0].message,
      "sensory_delay = 0.5: a delay spans at most 100 control intervals of h = 2 dt, and at dt = "
      "0.001 "
      "this one would span 250: it must be in [0, 0.2] s, or dt must be in [0.002488, 0.1] for it");
}

TEST(SpecInput, NameLengthIsCountedInCharactersNotBytes) {
  std::string name;
  for (int i = 0; i < 200; ++i) name += "\xC3\xA9";  // 200 x U+00E9: 400 bytes
  EXPECT_TRUE(errors_of_text(json{{"name", name}, {"model", "sdp"}, {"trials", 1}}.dump()).empty());
  const auto errors =
      errors_of_text(json{{"name", name + "e"}, {"model", "sdp"}, {"trials", 1}}.dump());
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/name");
  EXPECT_NE(errors[0].message.find(
                "name has 201 characters: must be a non-empty string of at most 200 characters"),
            std::string::npos)
      << errors[0].message;
}

TEST(SpecInput, ControlCharactersAndNulInANameAreRefused) {
  for (const std::string& bad : {std::string("a\0b", 3), std::string("a\nb"), std::string("a\x7f"),
                                 std::string("a\xC2\x85")}) {
    const auto errors = errors_of_text(json{{"name", bad}, {"model", "sdp"}, {"trials", 1}}.dump());
    ASSERT_EQ(errors.size(), 1u) << describe(errors);
    EXPECT_EQ(errors[0].pointer, "/name");
    EXPECT_NE(errors[0].message.find("contains the control character U+"), std::string::npos)
        << errors[0].message;
  }
}

TEST(SpecInput, ANulInAKeyIsEscapedInTheMessageWhichGoesOnPastIt) {
  // what() is read up to its first NUL (a terminal, a DDS string): the NUL must not be in it.
  const std::string text =
      experiment_text(R"("parameters": {"no\u0000ise": 0.01, "no\u0000ise": 1})");
  try {
    parse_spec_text(text);
    FAIL() << "accepted";
  } catch (const SpecInvalid& error) {
    const std::string what = error.what();  // up to the first NUL, as everyone reads it
    EXPECT_NE(what.find("duplicate key \"no\\u0000ise\": each key may appear once"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("/parameters/no\\u0000ise"), std::string::npos) << what;
  }
}

TEST(SpecInput, DescriptionMayHaveLinesButNoOtherControlCharacters) {
  EXPECT_TRUE(errors_of_text(experiment_text(R"("description": "line one\nline\ttwo")")).empty());
  const auto errors = errors_of_text(experiment_text(R"("description": "bell\u0007")"));
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/description");
  EXPECT_NE(errors[0].message.find("U+0007"), std::string::npos) << errors[0].message;
}

TEST(SpecInput, InvalidUtf8InTextIsRefusedAtItsPointer) {
  const auto errors =
      errors_of_text(std::string("{\"name\": \"a\xFF\", \"model\": \"sdp\", \"trials\": 1}"));
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_EQ(errors[0].pointer, "/name");
  EXPECT_NE(errors[0].message.find("UTF-8"), std::string::npos) << errors[0].message;
}

TEST(SpecInput, InvalidUtf8InADocumentBuiltInCodeIsRefusedNotThrownAsAJsonError) {
  json document = json::parse(experiment_text(R"("dt": 0.01)"));
  document["name"] = std::string("a\xC0\xAF");  // an overlong "/"
  try {
    parse_experiment(document);
    FAIL() << "accepted";
  } catch (const SpecInvalid& invalid) {
    ASSERT_EQ(invalid.errors().size(), 1u) << invalid.what();
    EXPECT_EQ(invalid.errors()[0].pointer, "/name");
    EXPECT_NE(invalid.errors()[0].message.find("not well-formed UTF-8"), std::string::npos)
        << invalid.what();
  }
}

TEST(SpecInput, DeepNestingIsRefusedBeforeItCanExhaustTheStack) {
  const std::string text = std::string(100000, '[') + std::string(100000, ']');
  const auto errors = errors_of_text(text);
  ASSERT_EQ(errors.size(), 1u) << describe(errors);
  EXPECT_NE(errors[0].message.find("more than the limit max_nesting_depth = 32"), std::string::npos)
      << errors[0].message;
}

TEST(SpecInput, PointJsonTextIsReadByTheSameStrictRules) {
  try {
    point_from_json(parse_json_text(R"({"speed": 4, "speed": 5})"));
    FAIL() << "accepted";
  } catch (const SpecInvalid& invalid) {
    EXPECT_EQ(invalid.errors().at(0).pointer, "/speed");
  }
}

}  // namespace
}  // namespace bikeofc::spec
