#pragma once
// Counts of points and results that saturate at the int64 maximum rather than overflow: a
// spec's sizes are compared with its limits, and a product over the limit must stay over it.

#include <cstdint>
#include <limits>

namespace bikeofc::spec::detail {

/// a * b for a, b >= 0, saturated at the int64 maximum.
inline std::int64_t saturating_product(std::int64_t a, std::int64_t b) {
  if (a != 0 && b > std::numeric_limits<std::int64_t>::max() / a) {
    return std::numeric_limits<std::int64_t>::max();
  }
  return a * b;
}

/// a * b, 0 unless both are positive, saturated at the int64 maximum: a term of a planning
/// cost (planning_cost.hpp), whose factors may be invalid yet.
inline std::int64_t positive_product(std::int64_t a, std::int64_t b) {
  if (a <= 0 || b <= 0) return 0;
  return saturating_product(a, b);
}

/// a + b for a, b >= 0, saturated at the int64 maximum.
inline std::int64_t saturating_sum(std::int64_t a, std::int64_t b) {
  return a > std::numeric_limits<std::int64_t>::max() - b ? std::numeric_limits<std::int64_t>::max()
                                                          : a + b;
}

}  // namespace bikeofc::spec::detail
