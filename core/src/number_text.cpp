// Whole numbers as text (number_text.hpp).

#include "bikeofc/core/number_text.hpp"

namespace bikeofc::core {

std::string with_thousands(std::int64_t value) {
  // Appended digit by digit: GCC 12 reports a false -Wrestrict on std::string::insert here
  // once it inlines it (its bug 105651), an error in CI's warnings-as-errors build.
  const std::string digits = std::to_string(value);
  const std::size_t sign = value < 0 ? 1 : 0;
  std::string grouped;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > sign && (digits.size() - i) % 3 == 0) grouped.push_back(',');
    grouped.push_back(digits[i]);
  }
  return grouped;
}

}  // namespace bikeofc::core
