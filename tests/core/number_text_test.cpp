// Whole numbers as text (core/number_text.hpp).

#include "bikeofc/core/number_text.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace bikeofc::core {
namespace {

TEST(NumberText, WithThousandsGroupsTheDigitsInThreesAfterTheSign) {
  EXPECT_EQ(with_thousands(0), "0");
  EXPECT_EQ(with_thousands(999), "999");
  EXPECT_EQ(with_thousands(1000), "1,000");
  EXPECT_EQ(with_thousands(123456), "123,456");
  EXPECT_EQ(with_thousands(1000000), "1,000,000");
  EXPECT_EQ(with_thousands(-123456), "-123,456");
  EXPECT_EQ(with_thousands(-1234567), "-1,234,567");
  EXPECT_EQ(with_thousands(std::numeric_limits<std::int64_t>::min()), "-9,223,372,036,854,775,808");
}

}  // namespace
}  // namespace bikeofc::core
