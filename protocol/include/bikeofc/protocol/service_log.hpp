#pragma once
// One-line log records of the services, on stderr: "<UTC time> <component>: <text>".
// Thread-safe; records from different threads never interleave.

#include <string_view>

namespace bikeofc::protocol {

void log_line(std::string_view component, std::string_view text);

}  // namespace bikeofc::protocol
