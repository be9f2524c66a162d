#pragma once
// The instruction sets the batched trial is compiled for (batched_trial_kernel.hpp), each in
// its own translation unit: doubles and SSE2 (the portable baseline) in batched_trial.cpp,
// AVX2 and AVX-512 in isa/*.cpp, which are compiled with those instruction sets and called
// only on a CPU that has them. Every one gives the same bits (docs/ARCHITECTURE.md, "Bit
// identity"), so the choice changes the speed alone.

#include <cstddef>
#include <span>
#include <variant>

#include "bikeofc/core/trial.hpp"

namespace bikeofc::core {

/// The sizes, alignments and member offsets of the types the translation units hand each
/// other, as one translation unit sees them: they must agree, or the AVX units' Eigen
/// (configured there for the portable build's 16-byte alignment) would read other layouts.
struct LaneAbiLayout {
  std::size_t point_size, point_align, law_offset, trial_settings_offset;
  std::size_t design_size, design_align, ah_offset, bh_offset, kalman_offset, lqr_offset;
  std::size_t result_size, key_size;
  bool operator==(const LaneAbiLayout&) const = default;
};

/// The layout as the including translation unit sees it.
// static: each unit its own copy (the point of it), never one merged by the linker.
static inline LaneAbiLayout this_unit_layout() {
  const PreparedPoint point{};
  const LqgDesign& d = std::get<LqgDesign>(point.law);
  const auto offset = [](const void* base, const void* member) {
    return static_cast<std::size_t>(static_cast<const char*>(member) -
                                    static_cast<const char*>(base));
  };
  return {sizeof(PreparedPoint),      alignof(PreparedPoint),
          offset(&point, &point.law), offset(&point, &point.spec.trial),
          sizeof(LqgDesign),          alignof(LqgDesign),
          offset(&d, &d.Ah),          offset(&d, &d.Bh),
          offset(&d, &d.kalman_gain), offset(&d, &d.lqr_gain),
          sizeof(TrialResult),        sizeof(TrialKey)};
}

using LaneKernel = void (*)(const PreparedPoint&, std::span<const TrialKey>,
                            std::span<TrialResult>);

/// One instruction set's kernel: its name, its lanes and, for the ones compiled in their own
/// unit, that unit's layout.
struct LaneIsa {
  const char* name;
  int width;
  LaneKernel run;
  LaneAbiLayout (*layout)();
  bool (*cpu_has)();
};

#if BIKEOFC_LANE_DISPATCH
void run_trials_avx2(const PreparedPoint&, std::span<const TrialKey>, std::span<TrialResult>);
LaneAbiLayout layout_avx2();
void run_trials_avx512(const PreparedPoint&, std::span<const TrialKey>, std::span<TrialResult>);
LaneAbiLayout layout_avx512();
#endif

}  // namespace bikeofc::core
