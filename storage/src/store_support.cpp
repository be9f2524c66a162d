// What the result store's tables share (store_support.hpp).

#include "store_support.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

namespace bikeofc::storage::detail {

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(millis));
  return text;
}

std::size_t column_count(const std::string& columns) {
  return static_cast<std::size_t>(std::count(columns.begin(), columns.end(), ',')) + 1;
}

std::string placeholders(std::size_t count) {
  std::string text = "?";
  for (std::size_t i = 1; i < count; ++i) text += ", ?";
  return text;
}

std::string multi_row_insert(const std::string& head, std::size_t columns, std::size_t rows,
                             const char* tail) {
  // Appended piece by piece: GCC 12 warns of a false overlap in `"(" + text + ")"`
  // (-Wrestrict).
  std::string row = "(";
  row += placeholders(columns);
  row += ")";
  std::string sql = head;
  sql += " VALUES ";
  sql += row;
  for (std::size_t i = 1; i < rows; ++i) {
    sql += ", ";
    sql += row;
  }
  sql += tail;
  return sql;
}

std::size_t rows_per_insert() {
  constexpr std::size_t fallback = 64;
  const char* text = std::getenv("BIKEOFC_INSERT_ROWS");
  if (!text || !*text) return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return *end == '\0' && value >= 1 && value <= 512 ? static_cast<std::size_t>(value) : fallback;
}

}  // namespace bikeofc::storage::detail
