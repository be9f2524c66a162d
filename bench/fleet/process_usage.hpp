#pragma once
// What a process has used so far, read from /proc (Linux): its CPU time (user + system,
// all threads) and its memory (resident now, and the peak).

#include <sys/types.h>

#include <optional>

namespace bikeofc::bench {

struct ProcessUsage {
  double cpu_seconds = 0;
  double resident_mib = 0;       // VmRSS
  double peak_resident_mib = 0;  // VmHWM
};

/// Nothing if the process is gone.
std::optional<ProcessUsage> process_usage(pid_t pid);

}  // namespace bikeofc::bench
