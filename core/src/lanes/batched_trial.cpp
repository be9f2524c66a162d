// The batched trial's portable kernels (doubles, and the build's own batch: SSE2 in the
// portable build) and the choice among them and the instruction-set kernels of isa/*.cpp
// (lane_isas.hpp), made once per process.

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "batched_trial_kernel.hpp"
#include "bikeofc/core/batched_trials.hpp"
#include "bikeofc/core/check.hpp"
#include "lane_isas.hpp"

namespace bikeofc::core {
namespace {

void run_trials_doubles(const PreparedPoint& point, std::span<const TrialKey> keys,
                        std::span<TrialResult> results) {
  lane_kernel::run_in_lanes<double>(point, keys, results);
}
void run_trials_native(const PreparedPoint& point, std::span<const TrialKey> keys,
                       std::span<TrialResult> results) {
  lane_kernel::run_in_lanes<NativeBatch>(point, keys, results);
}
bool always() { return true; }

// Every kernel of this build, narrowest first; the native batch is SSE2 in the portable build.
// The AVX kernels exist in the portable x86-64 build only: a build for the machine it runs on
// (BIKEOFC_NATIVE) is not batched at all: its Eigen, which computes each point's design, sums
// in another order (eigen_order_known()).
const std::vector<LaneIsa>& compiled_isas() {
  static const std::vector<LaneIsa> isas = [] {
    std::vector<LaneIsa> out{{"doubles", 1, run_trials_doubles, this_unit_layout, always}};
    if (lane_width < NativeBatch >> 1)
      out.push_back({NativeBatch::arch_type::name(), lane_width<NativeBatch>, run_trials_native,
                     this_unit_layout, always});
#if BIKEOFC_LANE_DISPATCH
    out.push_back({"avx2", 4, run_trials_avx2, layout_avx2,
                   [] { return __builtin_cpu_supports("avx2") != 0; }});
    out.push_back({"avx512", 8, run_trials_avx512, layout_avx512, [] {
                     return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
                   }});
#endif
    return out;
  }();
  return isas;
}

// The kernels this CPU runs, narrowest first. A unit whose layout differs from this one's is
// a build fault that would corrupt results: refused, loudly.
const std::vector<LaneIsa>& runnable_isas() {
  static const std::vector<LaneIsa> isas = [] {
    std::vector<LaneIsa> out;
    for (const LaneIsa& isa : compiled_isas()) {
      if (!isa.cpu_has()) continue;
      BIKEOFC_CHECK(isa.layout() == this_unit_layout(),
                    "the batched trial's unit for " + std::string(isa.name) +
                        " sees other type layouts than the portable code");
      out.push_back(isa);
    }
    return out;
  }();
  return isas;
}

const LaneIsa& isa_of_width(int width) {
  for (const LaneIsa& isa : runnable_isas())
    if (isa.width == width) return isa;
  BIKEOFC_CHECK(false, "a lane width this build or CPU does not offer: " + std::to_string(width));
  std::abort();
}

std::string runnable_names() {
  std::string names;
  for (const LaneIsa& isa : runnable_isas())
    names += (names.empty() ? "" : ", ") + std::string(isa.name);
  return names;
}

}  // namespace

bool batched_trials_cover(const PreparedPoint& point) {
  const ModelKind model = point.spec.model.kind;
  if (!eigen_order_known()) return false;
  if (std::holds_alternative<PdFeedbackPaths>(point.law))
    return model == ModelKind::sdp || model == ModelKind::bikebot;
  return model == ModelKind::sdp || model == ModelKind::bdp;
}

std::vector<int> batched_lane_widths() {
  std::vector<int> widths;
  for (const LaneIsa& isa : runnable_isas()) widths.push_back(isa.width);
  return widths;
}

std::string lane_isa_name(int width) { return isa_of_width(width).name; }

int trial_lane_width() {
  static const int width = [] {
    const char* asked = std::getenv(trial_isa_variable);
    if (asked == nullptr || *asked == '\0') return runnable_isas().back().width;
    for (const LaneIsa& isa : runnable_isas())
      if (isa.name == std::string(asked)) return isa.width;
    throw std::invalid_argument(std::string(trial_isa_variable) + "=" + asked +
                                ": this build and CPU run the trials in one of " +
                                runnable_names());
  }();
  return width;
}

void run_trials_in_lanes(const PreparedPoint& point, std::span<const TrialKey> keys,
                         std::span<TrialResult> results, int width) {
  BIKEOFC_CHECK(results.size() == keys.size(), "one result per trial key");
  BIKEOFC_CHECK(batched_trials_cover(point), "run_trials_in_lanes on a point it does not cover");
  isa_of_width(width).run(point, keys, results);
}

void run_trials(const PreparedPoint& point, std::span<const TrialKey> keys,
                std::span<TrialResult> results) {
  BIKEOFC_CHECK(results.size() == keys.size(), "one result per trial key");
  if (!batched_trials_cover(point)) {
    for (std::size_t i = 0; i < keys.size(); ++i) results[i] = run_trial(point, keys[i]);
    return;
  }
  isa_of_width(trial_lane_width()).run(point, keys, results);
}

}  // namespace bikeofc::core
