#include "bikeofc/spec/computation.hpp"

#include "bikeofc/spec/experiment_spec.hpp"
#include "experiment_sections.hpp"

namespace bikeofc::spec {
namespace {

using detail::SpecKind;

/// SpecKind<K>'s `fact` of the kind of `computation`.
template <class Fact>
auto kind_fact(const Computation& computation, Fact&& fact) {
  return std::visit([&]<class Kind>(const Kind& kind) { return fact(kind, SpecKind<Kind>{}); },
                    computation);
}

}  // namespace

const char* kind_name(const Computation& computation) {
  // kName views a string literal, so its data() ends in a NUL.
  return std::visit([](const auto& kind) { return kind.kName.data(); }, computation);
}

bool stores_summaries(const Computation& computation) {
  return kind_fact(computation, []<class Kind, class Spec>(const Kind& kind, Spec) {
    if constexpr (Spec::kStoresSummaries) {
      return kind.store == TrialStore::summary;
    } else {
      return false;
    }
  });
}

const std::vector<std::string_view>& kind_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> list;
    for_each_kind([&]<class Kind>(std::type_identity<Kind>) { list.push_back(Kind::kName); });
    return list;
  }();
  return names;
}

std::optional<Computation> computation_of_kind(std::string_view kind,
                                               std::optional<std::int64_t> trials_per_point,
                                               std::string_view spec_json) {
  std::optional<Computation> computation;
  detail::visit_kind_named(kind, [&]<class Kind>(std::type_identity<Kind>) {
    if (auto stored = SpecKind<Kind>::stored(trials_per_point, spec_json))
      computation = std::move(*stored);
  });
  return computation;
}

std::optional<std::int64_t> trials_per_point(const Computation& computation) {
  return kind_fact(computation, [](const auto& kind, auto spec) {
    return decltype(spec)::trials_per_point(kind);
  });
}

std::int64_t results_total(const Computation& computation, std::int64_t points) {
  return kind_fact(computation, [&](const auto& kind, auto spec) {
    return decltype(spec)::results_total(kind, points);
  });
}

const char* results_noun(const Computation& computation) {
  return kind_fact(computation,
                   [](const auto&, auto spec) { return decltype(spec)::kResultsNoun; });
}

bool analyses_points(const Computation& computation) {
  return kind_fact(computation,
                   [](const auto&, auto spec) { return decltype(spec)::kAnalysesPoints; });
}

}  // namespace bikeofc::spec
