// `bikeofc boundary`: the traced boundary of [W]'s rider on the SDP in the (kb1, kb2) plane
// against the full grid it stands for (--check-grid evaluates every grid point), and bad
// axes refused by name.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_process.hpp"

namespace {

const std::string kPoint =
    "boundary --model sdp --controller pd_delay --subject A --speed 2 --dt 0.005 "
    "--x kb1=0:30 --y kb2=0:10 ";

TEST(BoundaryCommand, AgreesWithEveryPointOfTheGridItStandsFor) {
  const Output out = run_bikeofc(kPoint + "--coarse 9 --levels 2 --check-grid --format json");
  ASSERT_EQ(out.exit_code, 0) << out.text;
  const auto traced = nlohmann::json::parse(out.text);
  EXPECT_EQ(traced.at("lattice_points"), 33);
  EXPECT_EQ(traced.at("grid_points_classified_otherwise"), 0) << out.text;
  EXPECT_LT(traced.at("evaluations").get<int>(), traced.at("grid_evaluations").get<int>());
  ASSERT_FALSE(traced.at("polylines").empty()) << "rider A's SDP map has a stable band";
  for (const auto& line : traced.at("polylines")) {
    for (const auto& vertex : line) {
      EXPECT_GE(vertex.at(0).get<double>(), 0.0);
      EXPECT_LE(vertex.at(0).get<double>(), 30.0);
      EXPECT_GE(vertex.at(1).get<double>(), 0.0);
      EXPECT_LE(vertex.at(1).get<double>(), 10.0);
    }
  }
}

TEST(BoundaryCommand, RefusesAnAxisThatIsNoParameterOrLeavesItsRange) {
  const Output unknown = run_bikeofc("boundary --x wheel=0:1 --y kb2=0:10");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.text;
  EXPECT_NE(unknown.text.find("--x: wheel is not a numeric sweepable parameter"), std::string::npos)
      << unknown.text;
  const Output outside = run_bikeofc("boundary --x kb1=0:30 --y speed=0:5");
  EXPECT_EQ(outside.exit_code, 2) << outside.text;
  EXPECT_NE(outside.text.find("--y: speed = 0"), std::string::npos) << outside.text;
  EXPECT_NE(outside.text.find("is outside (0, 20]"), std::string::npos) << outside.text;
  const Output shape = run_bikeofc("boundary --x kb1 --y kb2=0:10");
  EXPECT_EQ(shape.exit_code, 2) << shape.text;
  EXPECT_NE(shape.text.find("expected NAME=LOW:HIGH"), std::string::npos) << shape.text;
}

}  // namespace
