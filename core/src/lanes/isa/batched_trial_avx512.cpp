// The batched trial in AVX-512's eight lanes (lane_isas.hpp). This unit alone is compiled with
// -mavx512f -mavx512dq (never -mfma: docs/ARCHITECTURE.md, "Bit identity",
// rule 1), and is called
// only on a CPU that has AVX-512F and DQ. Eigen is kept to the portable build's layout and to
// scalar code here: its packets would be four times as wide and, where the kernel used them, sum in
// another order.
#define EIGEN_DONT_VECTORIZE
#define EIGEN_MAX_ALIGN_BYTES 16
#define EIGEN_MAX_STATIC_ALIGN_BYTES 16

#include "../batched_trial_kernel.hpp"
#include "../lane_isas.hpp"

#if !defined(__AVX512F__) || !defined(__AVX512DQ__) || defined(__FMA__)
#error \
    "lanes/isa/batched_trial_avx512.cpp is compiled with -mavx512f -mavx512dq and without -mfma (core/CMakeLists.txt)"
#endif

namespace bikeofc::core {

void run_trials_avx512(const PreparedPoint& point, std::span<const TrialKey> keys,
                       std::span<TrialResult> results) {
  lane_kernel::run_in_lanes<xsimd::batch<double, xsimd::avx512f>>(point, keys, results);
}

LaneAbiLayout layout_avx512() { return this_unit_layout(); }

}  // namespace bikeofc::core
