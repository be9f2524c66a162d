#pragma once
// The coordinator's log records: protocol::log_line under the component "coordinator".

#include <string>

#include "bikeofc/protocol/service_log.hpp"

namespace bikeofc::coordinator {

inline void log(const std::string& text) { protocol::log_line("coordinator", text); }

}  // namespace bikeofc::coordinator
