#pragma once
// One simulated worker of the fleet bench: a real DDS participant that speaks the real
// protocol (protocol/endpoints.hpp) as bikeofc-worker does: it announces itself with its
// slots and the real core version, takes the assignments written to its partition, reports
// its busy slots' progress every second, and returns each job's result with one row per
// trial (or, for "store": "summary", its summary blocks), of the real size. Only the computing is
// simulated: a slot is busy for as long as a core takes at `trials_per_second`, and the rows are
// real trials of the job's point computed once (the first `replayed_trials` of each point) and
// replayed by trial index.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "bikeofc/protocol/deployment.hpp"

namespace bikeofc::bench {

struct SimulatedWorkerOptions {
  protocol::Deployment deployment;
  int slots = 64;
  double trials_per_second = 4400.0;  // per slot: a real core's rate through the runner
  int replayed_trials = 8;            // real trials computed per point, then replayed
  // Only what happens inside [window_start, window_end) is counted.
  std::chrono::system_clock::time_point window_start, window_end;
};

/// What the slots of one simulated worker did inside the window.
struct SlotStats {
  std::int64_t jobs = 0;    // results sent
  std::int64_t trials = 0;  // rows in them
  double slot_seconds = 0;  // slots x window length
  double idle_seconds = 0;  // slot time with no job
  // From sending a slot's result to receiving its next assignment (the coordinator's turn
  // around, one round trip included), one sample per assignment, in seconds.
  std::vector<double> assignment_latencies;
  std::int64_t malformed = 0;
  void add(const SlotStats& other);
};

/// Runs one simulated worker until `stop`; returns its window's statistics.
SlotStats run_simulated_worker(const SimulatedWorkerOptions& options,
                               const std::atomic<bool>& stop);

}  // namespace bikeofc::bench
