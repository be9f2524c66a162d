#pragma once
// The coordinator's log records: protocol::log_line under the component "coordinator".

#include <string>
#include <string_view>

#include "bikeofc/protocol/service_log.hpp"

namespace bikeofc::coordinator {

inline constexpr std::string_view kLogComponent = "coordinator";

inline void log(const std::string& text) { protocol::log_line(kLogComponent, text); }

}  // namespace bikeofc::coordinator
