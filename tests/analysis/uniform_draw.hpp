#pragma once
// A uniform draw on [0, 1) from a 64-bit generator's top 53 bits, the same on every platform
// (std::uniform_real_distribution is not specified bit for bit).

#include <random>

namespace bikeofc::analysis {

inline double uniform(std::mt19937_64& random) {
  return static_cast<double>(random() >> 11) * 0x1p-53;
}

}  // namespace bikeofc::analysis
