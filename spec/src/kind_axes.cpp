// The axes that a kind adds to its sweep (experiment_sections.hpp): a threshold's stimulus,
// or a boundary's plane (SpecKind<K>::add_axes, kinds/<kind>/spec/). They come last, after
// the sweep's own axes, and may be neither a sweep axis nor set in "parameters".

#include "experiment_sections.hpp"

namespace bikeofc::spec::detail {

bool is_axis(const Parameter* parameter, const std::vector<Axis>& axes) {
  for (const Axis& axis : axes) {
    if (axis.parameter == parameter) return true;
  }
  return false;
}

bool add_kind_axes(const ExperimentObject& object, const ComputationSection& computation, bool zip,
                   std::vector<Axis>& axes) {
  if (!computation.object) return true;
  return std::visit(
      [&]<class Kind>(const Kind& kind) {
        if constexpr (requires { SpecKind<Kind>::add_axes(object, kind, zip, axes); }) {
          return SpecKind<Kind>::add_axes(object, kind, zip, axes);
        } else {
          return true;
        }
      },
      *computation.object);
}

}  // namespace bikeofc::spec::detail
