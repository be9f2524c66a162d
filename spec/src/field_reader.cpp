#include "field_reader.hpp"

#include <iomanip>
#include <sstream>

namespace bikeofc::spec::detail {

std::string bound(double value) {
  std::ostringstream text;
  text << std::setprecision(12) << value;
  return text.str();
}

std::string closed_range(std::int64_t low, std::int64_t high) {
  std::string range("[");
  range.append(std::to_string(low)).append(", ").append(std::to_string(high)).append("]");
  return range;
}

}  // namespace bikeofc::spec::detail
