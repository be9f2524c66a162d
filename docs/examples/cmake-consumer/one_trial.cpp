// One closed-loop trial of the default point ([M]'s SDP at c = 0.015, true speed) through
// the installed core, printed as JSON: the same numbers as `bikeofc trial --json` for
// seed 1, point 0, trial 0, bit for bit.
#include <bikeofc/core/build_info.hpp>
#include <bikeofc/core/trial.hpp>
#include <cstdio>

int main() {
  using namespace bikeofc::core;
  const PreparedPoint point = prepare_point(PointSpec{});
  const TrialResult result = run_trial(point, TrialKey{.seed = 1, .point = 0, .trial = 0});
  std::printf(
      "{\"core_version\":\"%s\",\"skid\":%s,\"rms_cog_lean\":%.17g,\"max_curvature\":%.17g}\n",
      core_version(), result.skid ? "true" : "false", result.rms_cog_lean, result.max_curvature);
  return 0;
}
