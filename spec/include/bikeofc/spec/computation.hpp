#pragma once
// What an experiment computes at each sweep point: its kind. Each kind's computation is defined
// in its folder, kinds/<kind>/spec/<kind>_spec.hpp (docs/KINDS.md), and kinds/kinds.cmake
// lists the kinds; Computation is the variant of them in that order.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "bikeofc/kinds/spec_kinds.hpp"

namespace bikeofc::spec {

namespace detail {
template <class First, class... Kinds>
struct VariantOfKinds {  // First is void: it absorbs the list's leading comma
  using type = std::variant<Kinds...>;
};
}  // namespace detail
#define BIKEOFC_KIND_COMPUTATION(kind, Kind) , Kind##Computation
using Computation = detail::VariantOfKinds<void BIKEOFC_KINDS(BIKEOFC_KIND_COMPUTATION)>::type;
#undef BIKEOFC_KIND_COMPUTATION

/// Calls visit(std::type_identity<K>{}) for each kind's computation K, in the variant's order:
/// how a layer iterates the kinds (their names, their tables, their reports) without naming
/// them. A value's kind is dispatched with std::visit.
template <class Visitor>
constexpr void for_each_kind(Visitor&& visit) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (visit(std::type_identity<std::variant_alternative_t<I, Computation>>{}), ...);
  }
  (std::make_index_sequence<std::variant_size_v<Computation>>{});
}

/// The kind as specs ("kind") and the store (experiments.kind) spell it: its computation's
/// kName ("trials", "stability", ...; kinds/kinds.cmake lists the kinds).
const char* kind_name(const Computation& computation);
/// The kind names, in the variant's order.
const std::vector<std::string_view>& kind_names();
/// The computation of kind `kind` (kind_name's inverse) as the store keeps it: a trials
/// computation takes trials_per_point, the others none; a threshold computation is read from
/// the "threshold" object of `spec_json`, the experiment's document. std::nullopt for an
/// unknown kind, a trial count given (or missing) where the kind has none (needs one), or a
/// threshold (boundary) object that does not parse.
std::optional<Computation> computation_of_kind(std::string_view kind,
                                               std::optional<std::int64_t> trials_per_point,
                                               std::string_view spec_json);
/// The trial count of a trials computation; std::nullopt for the other kinds.
std::optional<std::int64_t> trials_per_point(const Computation& computation);
/// The most results an experiment of `points` sweep points stores: points x trials, one
/// analysis per point (for a boundary, at most every lattice point), or each threshold's
/// trial budget.
std::int64_t results_total(const Computation& computation, std::int64_t points);
/// What the results are called in progress output: "trials" or "analyses".
const char* results_noun(const Computation& computation);
/// Whether the experiment stores summary blocks rather than trial rows.
bool stores_summaries(const Computation& computation);
/// Whether each result is a point's stability analysis (a stability or boundary experiment).
bool analyses_points(const Computation& computation);

}  // namespace bikeofc::spec
