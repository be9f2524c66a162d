#include "bikeofc/spec/computation.hpp"

namespace bikeofc::spec {
namespace {

template <class... Visitors>
struct Overloaded : Visitors... {
  using Visitors::operator()...;
};
// Spelled out: clang 14 (the fuzz build) does not deduce an aggregate's template arguments.
template <class... Visitors>
Overloaded(Visitors...) -> Overloaded<Visitors...>;

}  // namespace

const char* kind_name(const Computation& computation) {
  return std::visit(Overloaded{[](const TrialsComputation&) { return "trials"; },
                               [](const StabilityComputation&) { return "stability"; }},
                    computation);
}

std::optional<Computation> computation_of_kind(std::string_view kind,
                                               std::optional<std::int64_t> trials_per_point) {
  if (kind == kind_name(TrialsComputation{})) {
    if (!trials_per_point) return std::nullopt;
    return TrialsComputation{*trials_per_point};
  }
  if (kind == kind_name(StabilityComputation{})) {
    if (trials_per_point) return std::nullopt;
    return StabilityComputation{};
  }
  return std::nullopt;
}

std::optional<std::int64_t> trials_per_point(const Computation& computation) {
  if (const auto* trials = std::get_if<TrialsComputation>(&computation))
    return trials->trials_per_point;
  return std::nullopt;
}

std::int64_t results_per_point(const Computation& computation) {
  return std::visit(
      Overloaded{[](const TrialsComputation& trials) { return trials.trials_per_point; },
                 [](const StabilityComputation&) { return std::int64_t{1}; }},
      computation);
}

const char* results_noun(const Computation& computation) {
  return std::visit(Overloaded{[](const TrialsComputation&) { return "trials"; },
                               [](const StabilityComputation&) { return "analyses"; }},
                    computation);
}

}  // namespace bikeofc::spec
