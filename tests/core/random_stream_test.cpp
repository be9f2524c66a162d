// The trial's normal variates (core/src/random_stream.hpp): drawn eight at a time, as a trial
// interval does, they are the values of eight draws one by one, bit for bit.

#include "random_stream.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

namespace bikeofc::core {
namespace {

TEST(NormalStream, EightAtATimeAreTheVariatesOfEightDrawsOneByOne) {
  for (std::uint64_t trial = 0; trial < 200; ++trial) {
    NormalStream together({5, 3, trial});
    NormalStream one_by_one({5, 3, trial});
    // Also with a spare pending: an odd draw first.
    if (trial % 2 == 1) {
      ASSERT_EQ(together.next_normal(), one_by_one.next_normal());
    }
    for (int interval = 0; interval < 50; ++interval) {
      const auto drawn = together.next_normals<8>();
      for (const double value : drawn) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(value),
                  std::bit_cast<std::uint64_t>(one_by_one.next_normal()))
            << "trial " << trial << ", interval " << interval;
      }
    }
  }
}

}  // namespace
}  // namespace bikeofc::core
