#pragma once
// How a stored result row names who computed it: a stability row's provenance columns (text in
// the row), and a trial row's provenance_id, its batch's row of the provenance table for its
// worker and build (schemas/results.sql, version 13). For the result tables' INSERTs
// (result_row_inserts.hpp); not part of the store's interface.

#include <cstdint>
#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::storage::detail {

// The columns beside a result record's: who computed it, and when it was stored (a trial
// row has its run_seconds and a provenance_id instead: kTrialProvenanceColumns).
inline constexpr const char* kProvenanceColumns =
    ", worker, run_seconds, core_version, build_flags, stored_at";
inline constexpr int kProvenanceColumnCount = 5;
inline constexpr const char* kTrialProvenanceColumns = ", run_seconds, provenance_id";
inline constexpr int kTrialProvenanceColumnCount = 2;

// Binds a result row's provenance columns (kProvenanceColumns) from `index` on, the text
// unowned or copied (`copy_text`) into SQLite; `now` is the batch's stored_at.
struct ProvenanceColumns {
  const std::string& now;
  bool copy_text;
  void bind_text(Statement& insert, int index, const std::string& text) const {
    if (copy_text) {
      insert.bind(index, text);
    } else {
      insert.bind_unowned(index, text);
    }
  }
  template <class Row>
  void operator()(Statement& insert, int& index, const Row& row) const {
    bind_text(insert, index++, row.worker);
    insert.bind(index++, row.run_seconds);
    bind_text(insert, index++, row.core_version);
    bind_text(insert, index++, row.build_flags);
    bind_text(insert, index++, now);
  }
};

// A trial row's provenance (kTrialProvenanceColumns): its run_seconds and the id of its
// batch's provenance row for its worker, core version and build flags, inserted into the
// provenance table the first time the batch needs it (in the batch's transaction, so that a
// batch rolled back leaves none). A batch comes from a few workers: the last one asked for is
// checked first, then the few others.
class TrialProvenanceIds {
 public:
  TrialProvenanceIds(Connection& db, const std::string& now) : db_(db), now_(now) {}
  void operator()(Statement& insert, int& index, const StoredTrial& row) {
    insert.bind(index++, row.run_seconds);
    insert.bind(index++, id_of(row));
  }

 private:
  struct Known {
    const StoredTrial* row;  // the first row of its provenance (the batch outlives this)
    std::int64_t id;
  };
  static bool same(const StoredTrial& a, const StoredTrial& b) {
    return a.worker == b.worker && a.core_version == b.core_version &&
           a.build_flags == b.build_flags;
  }
  std::int64_t id_of(const StoredTrial& row) {
    if (last_ < known_.size() && same(*known_[last_].row, row)) return known_[last_].id;
    for (last_ = 0; last_ < known_.size(); ++last_) {
      if (same(*known_[last_].row, row)) return known_[last_].id;
    }
    auto insert = db_.cached(
        "INSERT INTO provenance (worker, core_version, build_flags, stored_at) "
        "VALUES (?, ?, ?, ?)");
    insert->bind(1, row.worker);
    insert->bind(2, row.core_version);
    insert->bind(3, row.build_flags);
    insert->bind(4, now_);
    insert->step();
    insert->reset();
    known_.push_back({&row, db_.last_insert_id()});
    return known_[last_].id;
  }

  Connection& db_;
  const std::string& now_;
  std::vector<Known> known_;
  std::size_t last_ = 0;
};

}  // namespace bikeofc::storage::detail
