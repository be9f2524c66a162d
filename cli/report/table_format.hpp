#pragma once
// Aligned text tables and CSV for the read-only commands (results, experiments).

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace bikeofc::cli {

enum class Align { left, right };

struct TableColumn {
  std::string header;
  Align align = Align::right;
};

/// Rows of text cells under headers; printed as an aligned table or as CSV.
class Table {
 public:
  explicit Table(std::vector<TableColumn> columns);
  /// @pre cells.size() equals the number of columns (programmer error otherwise).
  void add_row(std::vector<std::string> cells);
  bool empty() const { return rows_.empty(); }
  /// Columns padded to their widest cell, two spaces apart, a rule under the headers.
  void print_aligned(std::ostream& out) const;
  /// RFC 4180: a header line, fields quoted when they hold a comma, quote or newline.
  void print_csv(std::ostream& out) const;

 private:
  std::vector<TableColumn> columns_;
  std::vector<std::vector<std::string>> rows_;
};

/// printf-style formatting of one number; "-" for NaN (undefined, e.g. no trials).
std::string format_number(double value, const char* format);
/// The shortest text that reads back as the same double (CSV, JSON); "" for NaN.
std::string exact_number(double value);
/// A swept value for a table cell: numbers with %.6g, strings as they are.
std::string format_value(const nlohmann::json& value);
/// A swept value for CSV: numbers exactly, strings as they are.
std::string exact_value(const nlohmann::json& value);
/// `text` in lines of at most `width` characters, broken after a '-', '_' or ' ' where one
/// falls in the line, else at the width; never empty (one "" line for "").
std::vector<std::string> wrap_text(const std::string& text, std::size_t width);
/// A duration for progress lines and ETAs: "42 s", "3.5 min", "1.2 h".
std::string format_duration(double seconds);
/// A double for JSON output: the number, or null for NaN and infinities.
nlohmann::ordered_json json_number(double value);
std::string csv_field(std::string_view text);

}  // namespace bikeofc::cli
