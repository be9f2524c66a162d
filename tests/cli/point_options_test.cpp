// The options of `model`, `trial` and `stability`, one per parameter of core's registry
// (cli/point_options.cpp): choices by name only and shown by name, a value out of range
// refused naming the option and its range with exit code 2 (bad input).

#include <gtest/gtest.h>

#include "cli_process.hpp"

namespace {

TEST(PointOptions, HelpShowsEachChoiceByName) {
  const Output help = bikeofc("model --help");
  EXPECT_EQ(help.exit_code, 0) << help.text;
  EXPECT_NE(help.text.find("--model TEXT:{sdp,bdp}"), std::string::npos) << help.text;
  EXPECT_NE(help.text.find("--delay-compensation TEXT:{naive,predictive}"), std::string::npos)
      << help.text;
  EXPECT_NE(help.text.find("--subject TEXT:{A,B,C,D,E,custom}"), std::string::npos) << help.text;
  EXPECT_EQ(help.text.find("->"), std::string::npos)
      << "a choice is shown with a number: " << help.text;
}

TEST(PointOptions, ANumberIsNoChoice) {
  const Output number = bikeofc("model --model 1 --json");
  EXPECT_EQ(number.exit_code, 2) << number.text;
  const Output name = bikeofc("model --model bdp --json");
  EXPECT_EQ(name.exit_code, 0) << name.text;
}

TEST(PointOptions, AValueOutOfRangeIsBadInputNamingTheOptionAndItsRange) {
  const Output run = bikeofc("model --speed-fraction -1");
  EXPECT_EQ(run.exit_code, 2) << run.text;
  EXPECT_NE(run.text.find("--speed-fraction: speed_fraction = -1: must be in (0, 10]"),
            std::string::npos)
      << run.text;
  const Output noise = bikeofc("stability --noise 0");
  EXPECT_EQ(noise.exit_code, 2) << noise.text;
  EXPECT_NE(noise.text.find("--noise: noise = 0: must be in (0, 10]"), std::string::npos)
      << noise.text;
}

}  // namespace
