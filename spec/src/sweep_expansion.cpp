// Sweep point i computed from the axes (sweep_expansion.hpp).

#include "sweep_expansion.hpp"

#include <stdexcept>

namespace bikeofc::spec {

namespace detail {

std::string_view to_string(AxisGenerator generator) {
  switch (generator) {
    case AxisGenerator::list:
      return "list";
    case AxisGenerator::linspace:
      return "linspace";
    case AxisGenerator::logspace:
      return "logspace";
  }
  return "list";
}

std::int64_t Axis::size() const {
  return generator == AxisGenerator::list ? static_cast<std::int64_t>(values.size()) : count;
}

nlohmann::json Axis::value(std::int64_t i) const {
  switch (generator) {
    case AxisGenerator::list:
      return values[static_cast<std::size_t>(i)];
    case AxisGenerator::linspace:
      return linspace_value(first, last, count, i);
    case AxisGenerator::logspace:
      return logspace_value(first, last, count, i);
  }
  return nullptr;
}

}  // namespace detail

std::vector<std::int64_t> SweepExpansion::choices(std::int64_t index) const {
  std::vector<std::int64_t> choice(axes.size());
  std::int64_t rest = index;
  for (std::size_t k = axes.size(); k-- > 0;) {
    const std::int64_t length = axes[k].size();
    choice[k] = zip ? index : rest % length;
    rest = zip ? rest : rest / length;
  }
  return choice;
}

namespace {

/// Applies the base values and this point's axis values in registry order, so that
/// "noise" comes before the noise_* that override it (and "subject" before its thirteen).
core::PointSpec resolve(const SweepExpansion& expansion,
                        const std::vector<nlohmann::json>& axis_values) {
  const auto& table = core::parameters();
  std::vector<const nlohmann::json*> by_index(table.size(), nullptr);
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (!expansion.base_values[i].is_null()) by_index[i] = &expansion.base_values[i];
  }
  for (std::size_t k = 0; k < expansion.axes.size(); ++k) {
    by_index[static_cast<std::size_t>(expansion.axes[k].parameter - table.data())] =
        &axis_values[k];
  }
  core::PointSpec point = expansion.base;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const nlohmann::json* value = by_index[i];
    if (value == nullptr) continue;
    if (table[i].is_numeric()) {
      table[i].set_number(point, value->get<double>());
    } else {
      table[i].set_choice(point, value->get_ref<const std::string&>());
    }
  }
  return point;
}

std::vector<nlohmann::json> axis_values(const SweepExpansion& expansion, std::int64_t index) {
  if (index < 0 || index >= expansion.count) {
    throw std::out_of_range("sweep point " + std::to_string(index) + " of an experiment of " +
                            std::to_string(expansion.count) + " points");
  }
  const std::vector<std::int64_t> choice = expansion.choices(index);
  std::vector<nlohmann::json> values;
  values.reserve(expansion.axes.size());
  for (std::size_t k = 0; k < expansion.axes.size(); ++k)
    values.push_back(expansion.axes[k].value(choice[k]));
  return values;
}

}  // namespace

core::PointSpec SweepExpansion::point_spec(std::int64_t index) const {
  return resolve(*this, axis_values(*this, index));
}

SweepPoint SweepExpansion::point(std::int64_t index) const {
  const std::vector<nlohmann::json> values = axis_values(*this, index);
  SweepPoint out;
  out.index = index;
  out.values = nlohmann::json::object();
  for (std::size_t k = 0; k < axes.size(); ++k)
    out.values[std::string(axes[k].parameter->name)] = values[k];
  out.point = resolve(*this, values);
  return out;
}

}  // namespace bikeofc::spec
