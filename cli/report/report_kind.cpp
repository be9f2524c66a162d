#include "report_kind.hpp"

#include "usage_error.hpp"

namespace bikeofc::cli {

void refuse_trials_flag(std::int64_t id, std::string_view kind) {
  throw UsageError("--trials: experiment " + std::to_string(id) + " is a " + std::string(kind) +
                   " experiment; it has no trials");
}

}  // namespace bikeofc::cli
