// Specs of boundary experiments ("kind": "boundary", docs/ADAPTIVE.md): the plane's two
// parameters become the last two axes, each the trace's finest lattice with exactly the
// tracer's coordinates, the boundary object's fields are refused naming the field and its
// allowed values, and the store's reading of the kind gives the same computation back.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "bikeofc/spec/experiment_spec.hpp"
#include "spec_errors.hpp"

namespace bikeofc::spec {
namespace {

using nlohmann::json;
using spec_test::errors_of;

json rider_boundary() {
  return json{{"name", "rider boundary"},
              {"kind", "boundary"},
              {"model", "bikebot"},
              {"parameters", {{"controller", "pd_delay"}, {"subject", "A"}}},
              {"sweep", {{"tau3", {0.2, 0.3}}}},
              {"boundary",
               {{"x", {{"parameter", "kb1"}, {"range", {0, 30}}}},
                {"y", {{"parameter", "kb2"}, {"range", {0.5, 10}}}},
                {"coarse_points", 7},
                {"levels", 3}}}};
}

TEST(BoundarySpec, ThePlaneIsTheLastTwoAxesOnTheTracersLattice) {
  const ExperimentSpec spec = parse_experiment(rider_boundary());
  const auto* boundary = std::get_if<BoundaryComputation>(&spec.computation);
  ASSERT_NE(boundary, nullptr);
  const int n = analysis::boundary_lattice_points(boundary->settings);
  ASSERT_EQ(n, 6 * 8 + 1);
  EXPECT_EQ(spec.point_count(), 2 * n * n);
  EXPECT_EQ(spec.axes, (std::vector<std::string>{"tau3", "kb1", "kb2"}));
  EXPECT_EQ(spec.results_total(), 2 * n * n) << "at most every lattice point";
  EXPECT_STREQ(kind_name(spec.computation), "boundary");
  EXPECT_STREQ(results_noun(spec.computation), "analyses");
  EXPECT_TRUE(analyses_points(spec.computation));
  // Sweep point g n^2 + i n + j is lattice point (i, j) of grid point g, at the tracer's own
  // coordinates bit for bit (the trace's polylines are interpolated between these values).
  for (const std::int64_t g : {0, 1}) {
    for (const int i : {0, 1, 17, n - 2, n - 1}) {
      for (const int j : {0, 5, 31, n - 1}) {
        const SweepPoint point = spec.point(g * n * n + i * n + j);
        EXPECT_EQ(point.values.at("kb1").get<double>(),
                  analysis::lattice_coordinate({0, 30}, i, n));
        EXPECT_EQ(point.values.at("kb2").get<double>(),
                  analysis::lattice_coordinate({0.5, 10}, j, n));
        EXPECT_EQ(point.values.at("tau3").get<double>(), g == 0 ? 0.2 : 0.3);
      }
    }
  }
}

TEST(BoundarySpec, TheStoreReadsTheSameComputationBack) {
  const ExperimentSpec spec = parse_experiment(rider_boundary());
  const auto read = computation_of_kind("boundary", std::nullopt, spec.document.dump());
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(*read, spec.computation);
  EXPECT_FALSE(computation_of_kind("boundary", 10, spec.document.dump()).has_value());
  EXPECT_FALSE(computation_of_kind("boundary", std::nullopt, "{}").has_value());
}

void expect_error(const json& document, const std::string& pointer, const std::string& part) {
  const auto errors = errors_of(document);
  bool found = false;
  for (const auto& error : errors)
    found = found || (error.pointer == pointer && error.message.find(part) != std::string::npos);
  std::string all;
  for (const auto& error : errors) all += error.pointer + ": " + error.message + "\n";
  EXPECT_TRUE(found) << "wanted " << pointer << ": ..." << part << "...; got\n" << all;
}

TEST(BoundarySpec, EachBrokenRuleIsRefusedNamingItsFieldAndWhatIsAllowed) {
  json same = rider_boundary();
  same["boundary"]["y"]["parameter"] = "kb1";
  expect_error(same, "/boundary/y/parameter", "x and y must be two different parameters");

  json swept = rider_boundary();
  swept["sweep"]["kb2"] = {1, 2};
  expect_error(swept, "/boundary/y/parameter", "kb2 is also a sweep axis");

  json set = rider_boundary();
  set["parameters"]["kb1"] = 10;
  expect_error(set, "/boundary/x/parameter", "kb1 is also set in /parameters");

  json fine = rider_boundary();
  fine["boundary"]["coarse_points"] = 101;
  fine["boundary"]["levels"] = 5;
  expect_error(fine, "/boundary/levels", "3201 lattice points per axis: at most 2049");

  json levels = rider_boundary();
  levels["boundary"]["levels"] = 11;
  expect_error(levels, "/boundary/levels", "levels = 11: must be an integer in [0, 10]");

  json outside = rider_boundary();
  outside["boundary"]["y"]["range"] = {0, 1e9};
  expect_error(outside, "/boundary/y/range/1", "kb2 = 1000000000.0: must be a number in");

  json empty = rider_boundary();
  empty["boundary"]["x"]["range"] = {3, 3};
  expect_error(empty, "/boundary/x/range", "must have low < high");

  json unknown = rider_boundary();
  unknown["boundary"]["level"] = 2;
  expect_error(unknown, "/boundary/level", "did you mean \"levels\"?");

  json trials = rider_boundary();
  trials["trials"] = 10;
  expect_error(trials, "/trials", "a boundary experiment analyses points");

  json zipped = rider_boundary();
  zipped["combine"] = "zip";
  expect_error(zipped, "/combine", "one boundary per grid point");

  json missing = rider_boundary();
  missing.erase("boundary");
  expect_error(missing, "/boundary", "required");

  json stray = rider_boundary();
  stray["kind"] = "stability";
  expect_error(stray, "/boundary", "only a \"kind\": \"boundary\" experiment has one");
}

}  // namespace
}  // namespace bikeofc::spec
