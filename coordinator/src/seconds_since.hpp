#pragma once
// Seconds of the steady clock since `start`: the coordinator's waits, deadlines and
// run-time figures.

#include <chrono>

namespace bikeofc::coordinator {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace bikeofc::coordinator
