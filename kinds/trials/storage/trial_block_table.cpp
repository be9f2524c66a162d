// The trial_blocks table (trial_block_table.hpp).

#include "trials/storage/trial_block_table.hpp"

#include <stdexcept>
#include <string>

#include "experiment_table.hpp"
#include "result_provenance.hpp"
#include "store_support.hpp"

namespace bikeofc::storage::detail {
namespace {

// trial_blocks' columns from its first trial on, in table order: the counts and bitmaps, then
// each measure's five (BIKEOFC_SUMMARY_MEASURES' order); run_seconds is a provenance column.
std::string block_columns() {
  std::string names = "first_trial, trials, skids, falls, skid_bits, fell_bits";
#define BIKEOFC_MEASURE_COLUMNS(member, set)                            \
  for (const char* part : {"_count", "_mean", "_m2", "_min", "_max"}) { \
    names += std::string(", ") + #member + part;                        \
  }
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_MEASURE_COLUMNS)
#undef BIKEOFC_MEASURE_COLUMNS
  return names;
}

void bind_block(Statement& insert, int& index, const core::TrialBlockSummary& block) {
  insert.bind(index++, block.first_trial);
  insert.bind(index++, std::int64_t{block.trials});
  insert.bind(index++, std::int64_t{block.skids});
  insert.bind(index++, std::int64_t{block.falls});
  // Two's complement, read back exactly.
  insert.bind(index++, static_cast<std::int64_t>(block.skid_bits));
  insert.bind(index++, static_cast<std::int64_t>(block.fell_bits));
#define BIKEOFC_BIND_MEASURE(member, set)   \
  insert.bind(index++, block.member.count); \
  insert.bind(index++, block.member.mean);  \
  insert.bind(index++, block.member.m2);    \
  insert.bind(index++, block.member.min);   \
  insert.bind(index++, block.member.max);
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_BIND_MEASURE)
#undef BIKEOFC_BIND_MEASURE
}

core::TrialBlockSummary read_block(const Statement& select, int& column) {
  core::TrialBlockSummary block;
  block.first_trial = select.column_int64(column++);
  block.trials = static_cast<std::int32_t>(select.column_int64(column++));
  block.skids = static_cast<std::int32_t>(select.column_int64(column++));
  block.falls = static_cast<std::int32_t>(select.column_int64(column++));
  block.skid_bits = static_cast<std::uint64_t>(select.column_int64(column++));
  block.fell_bits = static_cast<std::uint64_t>(select.column_int64(column++));
#define BIKEOFC_READ_MEASURE(member, set)             \
  block.member.count = select.column_int64(column++); \
  block.member.mean = select.column_double(column++); \
  block.member.m2 = select.column_double(column++);   \
  block.member.min = select.column_double(column++);  \
  block.member.max = select.column_double(column++);
  BIKEOFC_SUMMARY_MEASURES(BIKEOFC_READ_MEASURE)
#undef BIKEOFC_READ_MEASURE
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
  auto select = db_.cached(
      "SELECT experiment_id, point, " + block_columns() +
      ", worker, run_seconds, core_version, build_flags FROM trial_blocks "
      "WHERE experiment_id = ?1 AND (?2 IS NULL OR point = ?2) ORDER BY point, first_trial");
  select->bind(1, experiment_id);
  if (point) {
    select->bind(2, *point);
  } else {
    select->bind_null(2);
  }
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
