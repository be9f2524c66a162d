// SpecLimits (issue 10, item 5): every limit is refused as a SpecInvalid naming the limit by
// its name and value, so that the CLI exits 2 and says which one to raise.

#include <gtest/gtest.h>

#include <string>

#include "bikeofc/spec/experiment_spec.hpp"
#include "spec_errors.hpp"

namespace bikeofc::spec {
namespace {

using spec_test::errors_of_text;

std::string experiments(int count, int trials) {
  std::string text = R"({"experiments": [)";
  for (int i = 0; i < count; ++i) {
    if (i > 0) text += ", ";
    text += R"({"name": "e)" + std::to_string(i) + R"(", "model": "sdp", "trials": )" +
            std::to_string(trials) + "}";
  }
  return text + "]}";
}

TEST(SpecLimits, DefaultsAreTheDocumentedOnes) {
  const SpecLimits limits;
  EXPECT_EQ(limits.max_spec_bytes, 4 * 1024 * 1024);
  EXPECT_EQ(limits.max_nesting_depth, 32);
  EXPECT_EQ(limits.max_experiments, 1000);
  EXPECT_EQ(limits.max_points, 1'000'000);
  EXPECT_EQ(limits.max_results_per_experiment, 10'000'000);
  EXPECT_EQ(limits.max_results_per_submission, 10'000'000);
  EXPECT_EQ(limits.max_intervals_per_trial, 10'000'000);
}

TEST(SpecLimits, TextOverMaxSpecBytesIsRefusedBeforeItIsParsed) {
  // Malformed beyond the limit: the size is what is reported, so the text was not parsed.
  const std::string text =
      std::string(R"({"name": "m", "model": "sdp", "trials": 1, "description": ")") +
      std::string(4 * 1024 * 1024, 'x') + "\" this is not JSON";
  const auto errors = errors_of_text(text);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "");
  EXPECT_NE(errors[0].message.find("more than the limit max_spec_bytes = 4194304"),
            std::string::npos)
      << errors[0].message;
  EXPECT_THROW(parse_spec_text(text), std::invalid_argument);
}

TEST(SpecLimits, MaxSpecBytesIsConfigurable) {
  SpecLimits limits;
  limits.max_spec_bytes = 20;
  const auto errors = errors_of_text(experiments(1, 1), limits);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("max_spec_bytes = 20"), std::string::npos) << errors[0].message;
}

TEST(SpecLimits, MoreExperimentsThanMaxExperimentsAreRefused) {
  SpecLimits limits;
  limits.max_experiments = 2;
  EXPECT_TRUE(errors_of_text(experiments(2, 1), limits).empty());
  const auto errors = errors_of_text(experiments(3, 1), limits);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/experiments");
  EXPECT_NE(errors[0].message.find("3 experiments: more than the limit max_experiments = 2"),
            std::string::npos)
      << errors[0].message;
}

TEST(SpecLimits, TrialsSummedOverAFileAreBoundedByMaxResultsPerSubmission) {
  SpecLimits limits;
  limits.max_results_per_submission = 100;
  EXPECT_TRUE(errors_of_text(experiments(1, 60), limits).empty());
  const auto errors = errors_of_text(experiments(2, 60), limits);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/experiments");
  EXPECT_NE(errors[0].message.find(
                "120 results in all: more than the limit max_results_per_submission = 100"),
            std::string::npos)
      << errors[0].message;
}

// A stability experiment's results are its analyses, one per point: 40 points are 40
// results, not 40 points x some trial count.
TEST(SpecLimits, AStabilityExperimentCountsItsAnalysesAgainstTheLimits) {
  const std::string stability =
      R"({"name": "map", "model": "sdp", "kind": "stability",
          "sweep": {"speed_fraction": {"linspace": [0.5, 1.5, 40]}}})";
  SpecLimits limits;
  limits.max_results_per_experiment = 40;
  EXPECT_TRUE(errors_of_text(stability, limits).empty());
  limits.max_results_per_experiment = 39;
  const auto errors = errors_of_text(stability, limits);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/sweep");
  EXPECT_NE(errors[0].message.find(
                "40 points = 40 analyses: more than the limit max_results_per_experiment = 39"),
            std::string::npos)
      << errors[0].message;
  SpecLimits per_file;
  per_file.max_results_per_submission = 79;
  const auto file_errors =
      errors_of_text(R"({"experiments": [)" + stability + ", " + stability + "]}", per_file);
  ASSERT_EQ(file_errors.size(), 1u);
  EXPECT_NE(file_errors[0].message.find("80 results in all"), std::string::npos)
      << file_errors[0].message;
}

TEST(SpecLimits, FiftyLargeExperimentsAreRefusedAsOneSubmission) {
  // Like the issue's 9.3 KB file of 50 experiments of 1e7 trials each: each is within
  // max_results_per_experiment, together they are 50 times max_results_per_submission.
  std::string text = R"({"experiments": [)";
  for (int i = 0; i < 50; ++i) {
    if (i > 0) text += ", ";
    text +=
        R"({"name": "big", "model": "sdp", "trials": 10000, "sweep": {"speed_fraction": {"linspace": [0.5, 1.5, 1000]}}})";
  }
  text += "]}";
  const auto errors = errors_of_text(text);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find(
                "the file's 50 experiment(s) hold 500000000 results in all: more than the limit "
                "max_results_per_submission = 10000000"),
            std::string::npos)
      << errors[0].message;
}

// The file's total is checked on the experiments' shapes before any point is validated
// (issue 28: the 9.3 KB file of 50 at-limit experiments cost 29.7 s of CPU): a file over the
// total is refused for that alone, even where some of its points would break a core rule,
// which only the validation of every point finds.
TEST(SpecLimits, AFileOverItsTotalIsRefusedBeforeItsPointsAreValidated) {
  // Delays of up to 2 s at dt = 0.001: the points of the larger delays hold more control
  // intervals than the delay lines do (core::validate), a rule of each point.
  const std::string bad_points =
      R"({"name": "delays", "model": "sdp", "trials": 60, "dt": 0.001,
          "sweep": {"motor_delay": {"linspace": [0, 2, 5]}}})";
  ASSERT_FALSE(errors_of_text(bad_points).empty()) << "the points break a core rule";
  SpecLimits limits;
  limits.max_results_per_submission = 400;
  const auto errors =
      errors_of_text(R"({"experiments": [)" + bad_points + ", " + bad_points + "]}", limits);
  ASSERT_EQ(errors.size(), 1u) << errors[0].message;
  EXPECT_EQ(errors[0].pointer, "/experiments");
  EXPECT_NE(errors[0].message.find(
                "600 results in all: more than the limit max_results_per_submission = 400"),
            std::string::npos)
      << errors[0].message;
}

TEST(SpecLimits, TooManyPointsNamesMaxPoints) {
  SpecLimits limits;
  limits.max_points = 10;
  const auto errors = errors_of_text(R"({"name": "m", "model": "sdp", "trials": 1,
      "sweep": {"speed_fraction": {"linspace": [0.5, 1.5, 11]}}})",
                                     limits);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].message.find("11: must be in [1, 10] (more than the limit max_points = 10)"),
            std::string::npos)
      << errors[0].message;
}

TEST(SpecLimits, TooManyIntervalsNamesMaxIntervalsPerTrialAndTheDtItAllows) {
  const auto errors = errors_of_text(
      R"({"name": "m", "model": "sdp", "trials": 1, "duration": 3000, "dt": 0.0001})");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/dt");
  EXPECT_NE(errors[0].message.find("max_intervals_per_trial = 10000000; dt must be >= 0.00015"),
            std::string::npos)
      << errors[0].message;
}

}  // namespace
}  // namespace bikeofc::spec
