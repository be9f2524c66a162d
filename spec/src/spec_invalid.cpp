// The text of a SpecInvalid (experiment_spec.hpp): every error as "<pointer>: <message>",
// one per line.

#include <cstdio>

#include "bikeofc/spec/experiment_spec.hpp"

namespace bikeofc::spec {
namespace {

/// `text` with its control characters (C0 and DEL) written as JSON escapes (\u0000): a key
/// or value quoted in a message may hold any of them, and what() is read up to the first
/// NUL, over DDS and on a terminal alike.
std::string escaped_controls(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    if (code >= 0x20 && code != 0x7f) {
      out += c;
      continue;
    }
    char escape[8];
    std::snprintf(escape, sizeof escape, "\\u%04x", code);
    out += escape;
  }
  return out;
}

std::string joined_errors(const std::vector<SpecError>& errors) {
  std::string text;
  for (const auto& error : errors) {
    if (!text.empty()) text += '\n';
    text += escaped_controls(error.pointer.empty() ? std::string("(document)") : error.pointer) +
            ": " + escaped_controls(error.message);
  }
  return text.empty() ? std::string("invalid experiment spec") : text;
}

}  // namespace

SpecInvalid::SpecInvalid(std::vector<SpecError> errors)
    : std::invalid_argument(joined_errors(errors)), errors_(std::move(errors)) {}

}  // namespace bikeofc::spec
