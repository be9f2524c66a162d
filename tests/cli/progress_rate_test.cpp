// `bikeofc run`'s ETA comes from the rate measured while results arrive, not from the start.

#include "progress_rate.hpp"

#include <gtest/gtest.h>

#include "table_format.hpp"

namespace {

using bikeofc::cli::ProgressRate;
using std::chrono::milliseconds;

TEST(ProgressRate, TheServicesStartDoesNotSlowTheMeasuredRate) {
  ProgressRate rate;
  const auto start = ProgressRate::Clock::now();
  // 5 s of start-up with nothing stored, polled every 100 ms ...
  for (int i = 0; i <= 50; ++i) rate.add(start + milliseconds(100 * i), 0);
  EXPECT_FALSE(rate.per_second());
  // ... then 10 results per second: after 2 s the rate is 10/s, not 20 / 7 s.
  for (int i = 1; i <= 20; ++i) rate.add(start + milliseconds(5000 + 100 * i), i);
  ASSERT_TRUE(rate.per_second());
  EXPECT_NEAR(*rate.per_second(), 10.0, 1e-9);  // absolute
  ASSERT_TRUE(rate.seconds_left(100));
  EXPECT_NEAR(*rate.seconds_left(100), 8.0, 1e-9);  // 80 left at 10/s; absolute
}

TEST(ProgressRate, NoRateBeforeASecondOfResults) {
  ProgressRate rate;
  const auto start = ProgressRate::Clock::now();
  rate.add(start, 0);
  rate.add(start + milliseconds(300), 5);
  EXPECT_FALSE(rate.per_second());
  EXPECT_FALSE(rate.seconds_left(100));
}

TEST(ProgressRate, ResumedRunsCountFromWhatWasStored) {
  ProgressRate rate;
  const auto start = ProgressRate::Clock::now();
  rate.add(start, 500);
  rate.add(start + milliseconds(2000), 500);
  rate.add(start + milliseconds(4000), 540);
  ASSERT_TRUE(rate.per_second());
  EXPECT_NEAR(*rate.per_second(), 20.0, 1e-9);  // absolute
}

TEST(WrapText, BreaksLongNamesAtDashesAndKeepsEveryCharacter) {
  const auto lines = bikeofc::cli::wrap_text("maris2023-fig9-sdp-speed-noise", 16);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "maris2023-fig9-");
  EXPECT_EQ(lines[1], "sdp-speed-noise");
  EXPECT_EQ(bikeofc::cli::wrap_text("short", 16), std::vector<std::string>{"short"});
}

}  // namespace
