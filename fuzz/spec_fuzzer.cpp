// libFuzzer target for the spec parser and validator (issue 10, item 10): any text must give
// experiments or a SpecInvalid, never another exception, a crash or undefined behaviour; and
// every point of an accepted spec must round-trip through its point JSON bit for bit.
// Built and run by scripts/fuzz (clang, -fsanitize=fuzzer,address,undefined).

#include <cstdint>
#include <cstdlib>
#include <string>

#include "bikeofc/spec/experiment_spec.hpp"

namespace {

using bikeofc::spec::SpecInvalid;

// Smaller sweeps than the default limits, so that one input takes milliseconds, not seconds;
// every other limit is the default.
bikeofc::spec::SpecLimits fuzz_limits() {
  bikeofc::spec::SpecLimits limits;
  limits.max_points = 2000;
  return limits;
}

void check_round_trip(const bikeofc::core::PointSpec& point) {
  const nlohmann::json once = bikeofc::spec::point_to_json(point);
  const nlohmann::json twice = bikeofc::spec::point_to_json(bikeofc::spec::point_from_json(once));
  if (once.dump() != twice.dump()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const bikeofc::spec::SpecLimits limits = fuzz_limits();
  try {
    for (const auto& experiment : bikeofc::spec::parse_spec_text(text, limits)) {
      const std::int64_t count = experiment.point_count();
      if (count < 1 || experiment.results_total() < 1) std::abort();
      check_round_trip(experiment.point(0).point);
      check_round_trip(experiment.point(count - 1).point);
      if (experiment.point(count / 2).index != count / 2) std::abort();
    }
  } catch (const SpecInvalid& invalid) {
    if (invalid.errors().empty()) std::abort();
  }
  // The same text as the point JSON a job carries to a worker.
  try {
    check_round_trip(bikeofc::spec::point_from_json(bikeofc::spec::parse_json_text(text, limits)));
  } catch (const SpecInvalid&) {
  }
  return 0;
}
