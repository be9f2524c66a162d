#include "bikeofc/storage/database_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

namespace bikeofc::storage {
namespace {

std::string utc_now_seconds() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "?";
  return name;
}

std::string read_all(int descriptor) {
  std::string text;
  char buffer[512];
  off_t offset = 0;
  for (;;) {
    const ssize_t n = pread(descriptor, buffer, sizeof buffer, offset);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    offset += n;
  }
  return text;
}

// The lock file's text: "host H\npid P\nsince T\n".
DatabaseLockHolder parse_holder(const std::string& text) {
  DatabaseLockHolder holder{"?", "?", "?"};
  std::istringstream lines(text);
  std::string key, value;
  while (lines >> key && std::getline(lines >> std::ws, value)) {
    if (key == "host") holder.host = value;
    if (key == "pid") holder.pid = value;
    if (key == "since") holder.since = value;
  }
  return holder;
}

// The holder writes its record right after taking the lock: a reader that comes in between
// finds the file empty (or still the previous holder's) for a moment.
DatabaseLockHolder read_holder(int descriptor) {
  std::string text;
  for (int attempt = 0; attempt < 20; ++attempt) {
    text = read_all(descriptor);
    if (text.find("since ") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  return parse_holder(text);
}

}  // namespace

DatabaseInUse::DatabaseInUse(const std::string& database_path, DatabaseLockHolder holder)
    : std::runtime_error("database " + database_path + " is in use by the coordinator on host " +
                         holder.host + ", pid " + holder.pid + " since " + holder.since),
      holder_(std::move(holder)) {}

std::string DatabaseLock::lock_path_for(const std::string& database_path) {
  return database_path + "-coordinator.lock";
}

DatabaseLock::DatabaseLock(const std::string& database_path)
    : lock_path_(lock_path_for(database_path)) {
  if (database_path.empty() || database_path == ":memory:") {
    throw std::invalid_argument("database lock: needs a database file, not \"" + database_path +
                                "\"");
  }
  descriptor_ = open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (descriptor_ < 0) {
    throw std::runtime_error("cannot create the lock file '" + lock_path_ + "' of database " +
                             database_path + ": " + std::strerror(errno));
  }
  if (flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    if (error == EWOULDBLOCK) {
      DatabaseLockHolder holder = read_holder(descriptor_);
      close(descriptor_);
      throw DatabaseInUse(database_path, std::move(holder));
    }
    close(descriptor_);
    throw std::runtime_error("cannot lock '" + lock_path_ + "' (database " + database_path +
                             "): " + std::strerror(error));
  }
  // The record is for the next taker's message only: failing to write it (a full disk)
  // does not stop this coordinator, which holds the lock all the same.
  const std::string record = "host " + host_name() + "\npid " + std::to_string(getpid()) +
                             "\nsince " + utc_now_seconds() + "\n";
  if (ftruncate(descriptor_, 0) == 0) {
    [[maybe_unused]] const ssize_t written = pwrite(descriptor_, record.data(), record.size(), 0);
  }
}

std::optional<bool> DatabaseLock::held(const std::string& database_path) {
  const std::string lock_path = lock_path_for(database_path);
  struct stat file {};
  if (stat(lock_path.c_str(), &file) != 0) return false;
  std::ifstream locks("/proc/locks");
  if (!locks) return std::nullopt;
  // "1: FLOCK  ADVISORY  WRITE 2735 08:02:1837105 0 EOF": pid, device major:minor in hex,
  // inode in decimal; "2: -> FLOCK ..." is a process waiting for that lock, not holding it.
  // On an overlay file system the kernel names the lower file's device: the inode and the
  // holder's pid (from the lock file's record) then identify it.
  char device[32];
  std::snprintf(device, sizeof device, "%02x:%02x", major(file.st_dev), minor(file.st_dev));
  const std::string inode = std::to_string(file.st_ino);
  std::string recorded_pid;
  if (std::ifstream record(lock_path); record) {
    std::ostringstream text;
    text << record.rdbuf();
    recorded_pid = parse_holder(text.str()).pid;
  }
  for (std::string line; std::getline(locks, line);) {
    std::istringstream fields(line);
    std::string number, type, mode, access, pid, where;
    fields >> number >> type;
    if (type != "FLOCK") continue;
    fields >> mode >> access >> pid >> where;
    const auto colon = where.rfind(':');
    if (colon == std::string::npos || where.substr(colon + 1) != inode) continue;
    if (where.substr(0, colon) == device || pid == recorded_pid) return true;
  }
  return false;
}

DatabaseLock::~DatabaseLock() {
  if (descriptor_ >= 0) close(descriptor_);  // releases the flock
}

}  // namespace bikeofc::storage
