#pragma once
// Whole numbers as people read them in messages and documents.

#include <cstdint>
#include <string>

namespace bikeofc::core {

/// "1,000,000": the decimal digits in groups of three, a minus sign before the first.
std::string with_thousands(std::int64_t value);

}  // namespace bikeofc::core
