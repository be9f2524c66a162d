// The trial_blocks table (trial_block_table.hpp).

#include "trials/storage/trial_block_table.hpp"

#include <stdexcept>
#include <string>
#include <tuple>

#include "experiment_point_filter.hpp"
#include "experiment_table.hpp"
#include "record_columns.hpp"
#include "result_provenance.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {
namespace {

// trial_blocks' columns from its first trial on, in table order: a block's counts and
// outcome bitmaps, then each measure's moments (BIKEOFC_SUMMARY_MEASURES' order), its column
// the measure's name and the moment's suffix; run_seconds is a provenance column. Each named
// once here, bound and read in this order (record_columns.hpp's binds: a bitmap as its two's
// complement, read back exactly).
constexpr std::tuple kBlockCountFields{
    core::RecordField{"first_trial", &core::TrialBlockSummary::first_trial, "", "its first trial"},
    core::RecordField{"trials", &core::TrialBlockSummary::trials, "", "trials in the block"},
    core::RecordField{"skids", &core::TrialBlockSummary::skids, "", "of which skidded"},
    core::RecordField{"falls", &core::TrialBlockSummary::falls, "", "of which fell"},
    core::RecordField{"skid_bits", &core::TrialBlockSummary::skid_bits, "", "bit k: skidded"},
    core::RecordField{"fell_bits", &core::TrialBlockSummary::fell_bits, "", "bit k: fell"},
};
constexpr std::tuple kMomentFields{
    core::RecordField{"_count", &core::MeasureMoments::count, "", "trials in the set"},
    core::RecordField{"_mean", &core::MeasureMoments::mean, "", "their mean"},
    core::RecordField{"_m2", &core::MeasureMoments::m2, "", "sum of squared deviations"},
    core::RecordField{"_min", &core::MeasureMoments::min, "", "their least"},
    core::RecordField{"_max", &core::MeasureMoments::max, "", "their greatest"},
};
static_assert(std::tuple_size_v<decltype(kMomentFields)> ==
                  core::member_count<core::MeasureMoments>(),
              "every moment is a column");

// Calls visit(column name, value) for each of the block's columns above, in table order;
// `Block` is const for binding, not for reading.
template <class Block, class Visit>
void for_each_block_column(Block& block, Visit visit) {
  std::apply(
      [&](const auto&... field) { (visit(std::string(field.name), block.*field.member), ...); },
      kBlockCountFields);
// (The macro's parameter is not `member`, which would replace field.member.)
#define BIKEOFC_MEASURE_COLUMNS(measure, set)                                                 \
  std::apply(                                                                                 \
      [&](const auto&... field) {                                                             \
        (visit(std::string(#measure) + std::string(field.name), block.measure.*field.member), \
         ...);                                                                                \
      },                                                                                      \
      kMomentFields);
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_MEASURE_COLUMNS)
#undef BIKEOFC_MEASURE_COLUMNS
}

std::string block_columns() {
  std::string names;
  const core::TrialBlockSummary names_only;
  for_each_block_column(names_only, [&](const std::string& name, const auto&) {
    names += (names.empty() ? "" : ", ") + name;
  });
  return names;
}

void bind_block(Statement& insert, int& index, const core::TrialBlockSummary& block) {
  for_each_block_column(
      block, [&](const std::string&, const auto& value) { bind_value(insert, index++, value); });
}

core::TrialBlockSummary read_block(const Statement& select, int& column) {
  core::TrialBlockSummary block;
  for_each_block_column(
      block, [&](const std::string&, auto& value) { read_value(select, column++, value); });
  return block;
}

}  // namespace

std::int64_t TrialBlockTable::insert(std::span<const StoredTrialBlock> rows) {
  if (rows.empty()) return 0;
  // A statement per block: blocks are 64 times fewer than trial rows, and each row's
  // change tells whether its trials are new (a block stored before is ignored).
  static const std::string columns =
      "experiment_id, point, " + block_columns() + kProvenanceColumns;
  static const std::string sql = "INSERT INTO trial_blocks (" + columns + ") VALUES (" +
                                 placeholders(column_count(columns)) +
                                 ") ON CONFLICT (experiment_id, point, first_trial) DO NOTHING";
  const std::string now = utc_now();
  return saying_what_failed(
      "cannot store " + std::to_string(rows.size()) +
          " summary blocks (nothing of the batch "
          "stored)",
      [&] {
        Transaction transaction(db_);
        auto insert = db_.cached(sql);
        std::int64_t stored = 0;
        std::vector<std::pair<std::int64_t, std::int64_t>> new_trials;  // (experiment, trials)
        for (const StoredTrialBlock& row : rows) {
          int index = 1;
          insert->bind(index++, row.experiment_id);
          insert->bind(index++, row.point);
          bind_block(*insert, index, row.block);
          insert->bind(index++, row.worker);
          insert->bind(index++, row.block.run_seconds);
          insert->bind(index++, row.core_version);
          insert->bind(index++, row.build_flags);
          insert->bind(index++, now);
          try {
            insert->step();
          } catch (const StorageUnavailable&) {
            throw;
          } catch (const std::runtime_error& error) {
            throw std::runtime_error(
                "cannot store the summary of trials " + std::to_string(row.block.first_trial) +
                "+" + std::to_string(row.block.trials) + " (experiment " +
                std::to_string(row.experiment_id) + ", point " + std::to_string(row.point) + "): " +
                error.what() + " (unknown experiment or point?); nothing of the batch stored");
          }
          if (db_.changes() > 0) {
            stored += row.block.trials;
            if (new_trials.empty() || new_trials.back().first != row.experiment_id)
              new_trials.emplace_back(row.experiment_id, 0);
            new_trials.back().second += row.block.trials;
          }
          insert->reset();
        }
        add_results_done(db_, new_trials);
        transaction.commit();
        return stored;
      });
}

std::vector<StoredTrialBlock> TrialBlockTable::read(std::int64_t experiment_id,
                                                    std::optional<std::int64_t> point) {
  std::vector<StoredTrialBlock> rows;
  if (schema_version_ < kTrialBlocksSchemaVersion) return rows;
  auto select = db_.cached("SELECT experiment_id, point, " + block_columns() +
                           ", worker, run_seconds, core_version, build_flags FROM trial_blocks "
                           "WHERE " +
                           std::string(kExperimentPointFilter) + " ORDER BY point, first_trial");
  bind_experiment_point(*select, experiment_id, point);
  while (select->step()) {
    StoredTrialBlock row;
    row.experiment_id = select->column_int64(0);
    row.point = select->column_int64(1);
    int column = 2;
    row.block = read_block(*select, column);
    row.worker = select->column_text(column++);
    row.block.run_seconds = select->column_double(column++);
    row.core_version = select->column_text(column++);
    row.build_flags = select->column_text(column++);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::pair<std::int64_t, std::int64_t>> TrialBlockTable::trial_keys(
    std::int64_t experiment_id, std::int64_t point_begin, std::int64_t point_end) {
  std::vector<std::pair<std::int64_t, std::int64_t>> keys;
  if (schema_version_ < kTrialBlocksSchemaVersion) return keys;
  auto blocks = db_.cached(
      "SELECT point, first_trial, trials FROM trial_blocks WHERE experiment_id = ? AND point >= ? "
      "AND point < ? ORDER BY point, first_trial");
  blocks->bind(1, experiment_id);
  blocks->bind(2, point_begin);
  blocks->bind(3, point_end);
  while (blocks->step()) {
    const std::int64_t point = blocks->column_int64(0);
    const std::int64_t first = blocks->column_int64(1);
    const std::int64_t count = blocks->column_int64(2);
    for (std::int64_t trial = first; trial < first + count; ++trial)
      keys.emplace_back(point, trial);
  }
  return keys;
}

}  // namespace bikeofc::storage::detail
