#pragma once
// Rules for the free text of a spec (its name and description): well-formed UTF-8, counted
// in characters (code points) rather than bytes, and no control characters.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace bikeofc::spec::detail {

/// The number of code points of `text`, or nullopt if it is not well-formed UTF-8
/// (overlong forms, surrogates and code points above U+10FFFF are ill-formed too).
std::optional<std::size_t> utf8_length(std::string_view text);

/// The first control character of well-formed UTF-8 `text` as "U+0000", or nullopt: C0
/// (U+0000..U+001F, NUL included), DEL and C1 (U+0080..U+009F); with `allow_layout`, tab,
/// line feed and carriage return are allowed (a description may have lines).
std::optional<std::string> first_control_character(std::string_view text, bool allow_layout);

}  // namespace bikeofc::spec::detail
