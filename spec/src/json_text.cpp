// Strict reading of JSON text (experiment_spec.hpp, parse_json_text): nlohmann::json's own
// parser keeps the last of duplicate keys silently and reports an overflowing number or a
// NaN without saying where. This SAX handler builds the same DOM as json::parse while it
// tracks the JSON pointer of the value being read, so that every refusal names its place.

#include <string>
#include <unordered_set>
#include <vector>

#include "bikeofc/spec/experiment_spec.hpp"
#include "parameters.hpp"

namespace bikeofc::spec {
namespace {

using nlohmann::json;

/// Drops nlohmann's "[json.exception.parse_error.101] " prefix: the rest says what and where.
std::string without_exception_prefix(std::string message) {
  if (auto end = message.find("] ");
      message.starts_with("[json.exception") && end != std::string::npos) {
    message = message.substr(end + 2);
  }
  return message;
}

/// True when the token the lexer stopped at is a spelling of NaN or Infinity (JavaScript's,
/// Python's or C's), which JSON does not have.
bool looks_like_non_finite(std::string_view token) {
  // The lexer's token string may hold what came before the value ("\"speed\": N").
  if (const auto separator = token.find_last_of(" \t\r\n:,[{");
      separator != std::string_view::npos) {
    token.remove_prefix(separator + 1);
  }
  if (token.starts_with('-') || token.starts_with('+')) token.remove_prefix(1);
  if (token.empty()) return false;
  const char first = token.front();
  // "null" starts with n too; "nu" is not a NaN.
  return first == 'N' || first == 'I' || first == 'i' || (token.starts_with("na"));
}

class StrictDomReader {
 public:
  StrictDomReader(json& result, std::int64_t max_nesting_depth)
      : dom_(result, false), max_depth_(max_nesting_depth) {}

  std::vector<SpecError> errors;

  bool null() {
    return scalar([&] { return dom_.null(); });
  }
  bool boolean(bool value) {
    return scalar([&] { return dom_.boolean(value); });
  }
  bool number_integer(json::number_integer_t value) {
    return scalar([&] { return dom_.number_integer(value); });
  }
  bool number_unsigned(json::number_unsigned_t value) {
    return scalar([&] { return dom_.number_unsigned(value); });
  }
  bool number_float(json::number_float_t value, const json::string_t& raw) {
    return scalar([&] { return dom_.number_float(value, raw); });
  }
  bool string(json::string_t& value) {
    return scalar([&] { return dom_.string(value); });
  }
  bool binary(json::binary_t& value) {
    return scalar([&] { return dom_.binary(value); });
  }

  bool start_object(std::size_t length) { return open(false) && dom_.start_object(length); }
  bool start_array(std::size_t length) { return open(true) && dom_.start_array(length); }
  bool end_object() { return close() && dom_.end_object(); }
  bool end_array() { return close() && dom_.end_array(); }

  bool key(json::string_t& key) {
    Frame& frame = frames_.back();
    frame.key = key;
    frame.has_key = true;
    if (!frame.keys.insert(key).second) {
      errors.push_back(
          {pointer(), "duplicate key \"" + key +
                          "\": each key may appear once in an object (give the field once)"});
    }
    return dom_.key(key);
  }

  bool parse_error(std::size_t /*position*/, const std::string& last_token,
                   const nlohmann::detail::exception& error) {
    const std::string where = pointer();
    const std::string field = detail::field_name_at(where);
    const std::string allowed = detail::allowed_values_at(where);
    const std::string shown = field.empty() ? last_token : field + " = " + last_token;
    const std::string rule = allowed.empty() ? "" : "; " + field + " must be " + allowed;
    if (error.id == 406) {  // out_of_range.406: a number beyond the range of a double
      errors.push_back({where, shown + ": not a finite number (it overflows a double)" + rule});
    } else if (looks_like_non_finite(last_token)) {
      errors.push_back({where, "malformed JSON: " + without_exception_prefix(error.what()) +
                                   " (JSON has no NaN or Infinity)" + rule});
    } else {
      errors.push_back({where, "malformed JSON: " + without_exception_prefix(error.what())});
    }
    return false;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t elements = 0;  // array: values completed so far (the next one's index)
    bool has_key = false;      // object: a key read, its value not yet completed
    std::string key;
    std::unordered_set<std::string> keys;
  };

  template <typename Add>
  bool scalar(Add&& add) {
    const bool ok = add();
    completed();
    return ok;
  }
  void completed() {
    if (frames_.empty()) return;
    Frame& frame = frames_.back();
    if (frame.array) {
      ++frame.elements;
    } else {
      frame.has_key = false;
    }
  }
  bool open(bool array) {
    if (static_cast<std::int64_t>(frames_.size()) >= max_depth_) {
      errors.push_back({pointer(), "nested more than " + std::to_string(max_depth_) +
                                       " levels deep: more than the limit max_nesting_depth = " +
                                       std::to_string(max_depth_)});
      return false;
    }
    frames_.push_back({});
    frames_.back().array = array;
    return true;
  }
  bool close() {
    frames_.pop_back();
    completed();
    return true;
  }
  std::string pointer() const {
    std::string out;
    for (const Frame& frame : frames_) {
      if (frame.array) {
        out = detail::pointer_child(out, frame.elements);
      } else if (frame.has_key) {
        out = detail::pointer_child(out, frame.key);
      }
    }
    return out;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::int64_t max_depth_;
  std::vector<Frame> frames_;
};

}  // namespace

nlohmann::json parse_json_text(std::string_view text, const SpecLimits& limits) {
  if (static_cast<std::int64_t>(text.size()) > limits.max_spec_bytes) {
    throw SpecInvalid({{"", "the text is " + std::to_string(text.size()) +
                                " bytes: more than the limit max_spec_bytes = " +
                                std::to_string(limits.max_spec_bytes)}});
  }
  json result;
  StrictDomReader reader(result, limits.max_nesting_depth);
  const bool ok = json::sax_parse(text, &reader);
  if (!reader.errors.empty()) throw SpecInvalid(std::move(reader.errors));
  if (!ok) throw SpecInvalid(std::vector<SpecError>{{"", "malformed JSON"}});
  return result;
}

}  // namespace bikeofc::spec
