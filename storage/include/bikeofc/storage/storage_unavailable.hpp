#pragma once
// The store cannot write (or read) its file for a reason outside bikeofc: a full disk, an
// I/O error, a file that became read-only. Distinct from other errors so that the
// coordinator can fail the affected experiments with this message and resume once the
// cause is gone; the ResultStore that threw stays usable and its database intact (the
// failed transaction is rolled back whole).

#include <stdexcept>
#include <string>
#include <string_view>

namespace bikeofc::storage {

enum class StorageProblem {
  disk_full,  // SQLITE_FULL: "the disk holding FILE is full"
  io_error,   // SQLITE_IOERR_*, SQLITE_CANTOPEN after the open (e.g. a vanished directory)
  read_only,  // SQLITE_READONLY_*: the file or its directory cannot be written; or the file
              // was deleted or replaced while open (writing on would lose the rows)
};

std::string_view to_string(StorageProblem problem);

class StorageUnavailable : public std::runtime_error {
 public:
  StorageUnavailable(StorageProblem problem, const std::string& message)
      : std::runtime_error(message), problem_(problem) {}
  StorageProblem problem() const { return problem_; }

 private:
  StorageProblem problem_;
};

}  // namespace bikeofc::storage
