// The trial's normal variates (core/src/lanes/random_stream.hpp): drawn eight at a time, as a trial
// interval does, they are the values of its pairs drawn in order, bit for bit; in lanes, each
// lane's are its own trial's at width 1.

#include "lanes/random_stream.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <random>
#include <vector>

namespace bikeofc::core {
namespace {

// Each lane's variates are those of its trial alone at width 1, bit for bit, whichever lanes
// are wanted in an interval (a lane not wanted draws nothing and gives zeros).
template <typename V>
void expect_lanes_follow_their_streams() {
  constexpr int width = lane_width<V>;
  std::mt19937_64 engine(17);
  std::vector<LaneNormalStreams<double>> alone(width);
  LaneNormalStreams<V> lanes;
  for (int lane = 0; lane < width; ++lane) {
    const TrialKey key{9, 4, static_cast<std::uint64_t>(lane)};
    alone[static_cast<std::size_t>(lane)].start_lane(0, key);
    lanes.start_lane(lane, key);
  }
  for (int interval = 0; interval < 2000; ++interval) {
    std::array<bool, width> wanted;
    for (bool& w : wanted) w = engine() % 4 != 0;
    const std::array<V, 8> drawn = lanes.template next_normals<4>(wanted);
    for (int lane = 0; lane < width; ++lane) {
      const auto l = static_cast<std::size_t>(lane);
      const std::array<double, 8> expected =
          wanted[l] ? alone[l].next_normals<4>({true}) : std::array<double, 8>{};
      for (std::size_t i = 0; i < 8; ++i) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(Lanes<V>::to_array(drawn[i])[l]),
                  std::bit_cast<std::uint64_t>(expected[i]))
            << "width " << width << ", lane " << lane << ", interval " << interval;
      }
    }
  }
}

TEST(LaneNormalStreams, EachLaneDrawsItsTrialsVariatesAsAtWidthOne) {
  expect_lanes_follow_their_streams<NativeBatch>();
}

// The pairs of an interval are drawn as pairs one by one would be: two calls for two pairs
// each give the four pairs of one call.
TEST(LaneNormalStreams, AnIntervalsVariatesAreThoseOfItsPairsDrawnInOrder) {
  for (std::uint64_t trial = 0; trial < 200; ++trial) {
    LaneNormalStreams<double> together, in_halves;
    together.start_lane(0, {5, 3, trial});
    in_halves.start_lane(0, {5, 3, trial});
    for (int interval = 0; interval < 50; ++interval) {
      const std::array<double, 8> drawn = together.next_normals<4>({true});
      const std::array<double, 4> first = in_halves.next_normals<2>({true});
      const std::array<double, 4> second = in_halves.next_normals<2>({true});
      for (std::size_t i = 0; i < 4; ++i) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(drawn[i]), std::bit_cast<std::uint64_t>(first[i]));
        ASSERT_EQ(std::bit_cast<std::uint64_t>(drawn[i + 4]),
                  std::bit_cast<std::uint64_t>(second[i]));
      }
    }
  }
}

}  // namespace
}  // namespace bikeofc::core
