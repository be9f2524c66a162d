#pragma once
// The rows of an experiment, or of one of its points when a point is given: the one WHERE
// condition and its binds for the tables keyed (experiment_id, point, ...).

#include <cstdint>
#include <optional>
#include <string_view>

#include "record_columns.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

/// Parameters ?1 and ?2 of a statement; bound by bind_experiment_point.
inline constexpr std::string_view kExperimentPointFilter =
    "experiment_id = ?1 AND (?2 IS NULL OR point = ?2)";

/// Binds kExperimentPointFilter's experiment and point (NULL: every point).
inline void bind_experiment_point(Statement& statement, std::int64_t experiment_id,
                                  const std::optional<std::int64_t>& point) {
  statement.bind(1, experiment_id);
  bind_value(statement, 2, point);
}

}  // namespace bikeofc::storage::detail
