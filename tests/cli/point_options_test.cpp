// The options of `model`, `trial` and `stability`, one per parameter of core's registry
// (cli/report/point_options.cpp): choices by name only and shown by name, a value out of range
// refused naming the option and its range with exit code 2 (bad input).

#include <gtest/gtest.h>

#include "cli_process.hpp"

namespace {

TEST(PointOptions, HelpShowsEachChoiceByName) {
  const Output help = run_bikeofc("model --help");
  EXPECT_EQ(help.exit_code, 0) << help.text;
  EXPECT_NE(help.text.find("--model TEXT:{sdp,bdp,bikebot}"), std::string::npos) << help.text;
  EXPECT_NE(
      help.text.find("--delay-compensation "
                     "TEXT:{naive,predictive,predictive_printed,predictive_from_measurement}"),
      std::string::npos)
      << help.text;
  EXPECT_NE(help.text.find("--subject TEXT:{A,B,C,D,E,mean,mean-sd,mean+sd,custom}"),
            std::string::npos)
      << help.text;
  EXPECT_EQ(help.text.find("->"), std::string::npos)
      << "a choice is shown with a number: " << help.text;
}

TEST(PointOptions, ANumberIsNoChoice) {
  const Output number = run_bikeofc("model --model 1 --json");
  EXPECT_EQ(number.exit_code, 2) << number.text;
  const Output name = run_bikeofc("model --model bdp --json");
  EXPECT_EQ(name.exit_code, 0) << name.text;
}

TEST(PointOptions, AValueOutOfRangeIsBadInputNamingTheOptionAndItsRange) {
  const Output run = run_bikeofc("model --speed-fraction -1");
  EXPECT_EQ(run.exit_code, 2) << run.text;
  EXPECT_NE(run.text.find("--speed-fraction: speed_fraction = -1: must be in (0, 10]"),
            std::string::npos)
      << run.text;
  const Output noise = run_bikeofc("stability --noise 0");
  EXPECT_EQ(noise.exit_code, 2) << noise.text;
  EXPECT_NE(noise.text.find("--noise: noise = 0: must be in (0, 10]"), std::string::npos)
      << noise.text;
}

// A parameter of the other controller's law is refused, not ignored: the PD rider has no
// learned motor noise, and bikeofc model (the OFC's design) has nothing to show for it.
TEST(PointOptions, AParameterOfTheOtherControllerIsBadInput) {
  const Output fraction = run_bikeofc("stability --controller pd_delay --motor-fraction 2");
  EXPECT_EQ(fraction.exit_code, 2) << fraction.text;
  EXPECT_NE(fraction.text.find("--motor-fraction: motor_fraction: applies to controller \"ofc\" "
                               "only, and this point's controller is \"pd_delay\""),
            std::string::npos)
      << fraction.text;
  const Output gain = run_bikeofc("trial --kb2 4.5");
  EXPECT_EQ(gain.exit_code, 2) << gain.text;
  EXPECT_NE(gain.text.find("--kb2: kb2: applies to controller \"pd_delay\" only"),
            std::string::npos)
      << gain.text;
  const Output model = run_bikeofc("model --controller pd_delay");
  EXPECT_EQ(model.exit_code, 2) << model.text;
  EXPECT_EQ(run_bikeofc("stability --controller pd_delay --kb2 4.5 --json").exit_code, 0);
}

}  // namespace
