// The trial's normal variates (core/src/random_stream.hpp): drawn eight at a time, as a trial
// interval does, they are the values of eight draws one by one, bit for bit; in lanes, each
// lane's are its own stream's.

#include "random_stream.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <random>
#include <vector>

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

// LaneNormalStreams: each lane's variates are its own NormalStream's, bit for bit, whichever
// lanes are wanted in an interval (a lane not wanted draws nothing and gives zeros).
template <typename V>
void expect_lanes_follow_their_streams() {
  constexpr int width = lane_width<V>;
  std::mt19937_64 engine(17);
  std::vector<NormalStream> scalar;
  LaneNormalStreams<V> lanes;
  for (int lane = 0; lane < width; ++lane) {
    scalar.emplace_back(TrialKey{9, 4, static_cast<std::uint64_t>(lane)});
    lanes.start_lane(lane, NormalStream(TrialKey{9, 4, static_cast<std::uint64_t>(lane)}));
  }
  for (int interval = 0; interval < 2000; ++interval) {
    std::array<bool, width> wanted;
    for (bool& w : wanted) w = engine() % 4 != 0;
    const std::array<V, 8> drawn = lanes.template next_normals<4>(wanted);
    for (int lane = 0; lane < width; ++lane) {
      const auto l = static_cast<std::size_t>(lane);
      const std::array<double, 8> expected =
          wanted[l] ? scalar[l].next_normals<8>() : std::array<double, 8>{};
      for (std::size_t i = 0; i < 8; ++i) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(Lanes<V>::to_array(drawn[i])[l]),
                  std::bit_cast<std::uint64_t>(expected[i]))
            << "width " << width << ", lane " << lane << ", interval " << interval;
      }
    }
  }
}

TEST(LaneNormalStreams, EachLaneDrawsItsOwnStreamsVariates) {
  expect_lanes_follow_their_streams<double>();
  expect_lanes_follow_their_streams<NativeBatch>();
}

}  // namespace
}  // namespace bikeofc::core
