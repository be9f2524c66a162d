// Single points through the C++ core, for bikeofc.trial, .stability, .model and .eigen:
// the point from keyword arguments by the CLI's own resolution
// (cli/report/point_options.hpp, the parameter registry's ranges and errors), its trials by
// cli::run_point_trials (the batched kernel, bit for bit the trials a worker stores), the
// registry itself for the package's docstrings and stub.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bikeofc/core/batched_trials.hpp"
#include "bikeofc/core/lqg_design.hpp"
#include "bikeofc/core/meijaard_benchmark.hpp"
#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/core/plant_eigenvalues.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial.hpp"
#include "module_parts.hpp"
#include "point_options.hpp"
#include "point_trials.hpp"
#include "record_output.hpp"
#include "trace_csv.hpp"
#include "usage_error.hpp"

namespace py = pybind11;

namespace bikeofc::python {
namespace {

const char* type_name(core::ParameterType type) {
  switch (type) {
    case core::ParameterType::number:
      return "number";
    case core::ParameterType::integer:
      return "integer";
    case core::ParameterType::choice:
      return "choice";
  }
  return "";
}

/// The registry as dicts: what the package's docstrings and stub are written from.
py::list parameters() {
  py::list list;
  for (const core::Parameter& p : core::parameters()) {
    py::dict entry;
    entry["name"] = std::string(p.name);
    entry["type"] = type_name(p.type);
    entry["unit"] = std::string(p.unit);
    entry["help"] = std::string(p.help);
    entry["convention"] = std::string(p.convention);
    entry["sweepable"] = p.sweepable;
    entry["shorthand"] = p.shorthand;
    entry["controller_only"] =
        p.controller_only ? py::object(py::str(core::to_string(*p.controller_only))) : py::none();
    const core::PointSpec defaults = p.default_point();
    if (p.is_numeric()) {
      entry["range"] = p.range.describe();
      const double value = p.get_number(defaults);
      entry["default"] = p.type == core::ParameterType::integer
                             ? py::object(py::int_(static_cast<std::int64_t>(value)))
                             : py::object(py::float_(value));
      entry["choices"] = py::list();
    } else {
      entry["range"] = py::none();
      entry["default"] = std::string(p.get_choice(defaults));
      py::list choices;
      for (auto choice : p.choices) choices.append(std::string(choice));
      entry["choices"] = choices;
    }
    list.append(entry);
  }
  return list;
}

// A CLI message names the option ("--speed-fraction: ..."); Python names the keyword.
std::string keyword_message(std::string message) {
  if (message.rfind("--", 0) != 0) return message;
  const std::size_t colon = message.find(':');
  for (std::size_t i = 2; i < colon && i < message.size(); ++i) {
    if (message[i] == '-') message[i] = '_';
  }
  if (colon == std::string::npos) return message.substr(2);
  // "speed_fraction: speed_fraction = 0: ..." says the name once.
  const std::string name = message.substr(2, colon - 2);
  if (message.compare(colon, name.size() + 2, ": " + name) == 0) return message.substr(colon + 2);
  return message.substr(2);
}

/// The point that keyword arguments describe: as `bikeofc trial --name value ...` resolves
/// it (registry order, the controller first, validate()). @throws cli::UsageError naming
/// the keyword.
core::PointSpec resolve(const py::dict& keywords) {
  const auto& table = core::parameters();
  cli::PointOptions options;
  for (const auto& [key, value] : keywords) {
    const std::string name = py::str(key);
    const core::Parameter* parameter = core::find_parameter(name);
    if (!parameter) {
      throw cli::UsageError(name +
                            ": not a parameter of a point (bikeofc.parameters() lists "
                            "them)");
    }
    const std::size_t i = static_cast<std::size_t>(parameter - table.data());
    const std::string shown = py::repr(value);
    const bool is_bool = py::isinstance<py::bool_>(value);
    switch (parameter->type) {
      case core::ParameterType::number:
        if (is_bool || !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
                         py::hasattr(value, "__float__")))
          throw cli::UsageError(name + " = " + shown + ": must be a number in " +
                                parameter->range.describe());
        options.numbers[i] = value.cast<double>();
        break;
      case core::ParameterType::integer:
        if (is_bool || !py::hasattr(value, "__index__"))
          throw cli::UsageError(name + " = " + shown + ": must be an integer in " +
                                parameter->range.describe());
        options.integers[i] = value.cast<std::int64_t>();
        break;
      case core::ParameterType::choice: {
        if (!py::isinstance<py::str>(value)) {
          std::string names;
          for (auto choice : parameter->choices)
            names += (names.empty() ? "" : ", ") + std::string(choice);
          throw cli::UsageError(name + " = " + shown + ": must be one of " + names);
        }
        const std::string text = value.cast<std::string>();
        if (std::find(parameter->choices.begin(), parameter->choices.end(), text) ==
            parameter->choices.end()) {
          std::string names;
          for (auto choice : parameter->choices)
            names += (names.empty() ? "" : ", ") + std::string(choice);
          throw cli::UsageError(name + " = '" + text + "': must be one of " + names);
        }
        options.choices[i] = text;
        break;
      }
    }
  }
  try {
    return cli::resolve_point(options);
  } catch (const cli::UsageError& error) {
    throw cli::UsageError(keyword_message(error.what()));
  }
}

void require_range(const char* name, std::int64_t value, std::int64_t low, std::int64_t high) {
  if (value < low || value > high)
    throw cli::UsageError(std::string(name) + " = " + std::to_string(value) + ": must be in [" +
                          std::to_string(low) + ", " + std::to_string(high) + "]");
}

py::dict trial_columns(std::span<const std::int64_t> indices,
                       std::span<const core::TrialResult> results) {
  py::dict columns;
  py::list trial;
  for (std::int64_t i : indices) trial.append(i);
  columns["trial"] = trial;
  // The fields of `bikeofc trial --json` and of the trials table, from the field list.
  core::for_each_field<core::TrialResult>([&](const auto& field) {
    py::list values;
    for (const core::TrialResult& r : results) {
      const auto& value = r.*field.member;
      using Value = std::decay_t<decltype(value)>;
      if constexpr (std::is_same_v<Value, std::optional<double>>) {
        values.append(value ? py::object(py::float_(*value)) : py::none());
      } else {
        values.append(value);
      }
    }
    columns[py::str(std::string(field.name))] = values;
  });
  return columns;
}

py::dict run_trials(const py::dict& keywords, std::int64_t trials, std::uint64_t seed,
                    std::uint64_t point_index, int threads) {
  require_range("trials", trials, 1, 1000000);
  require_range("threads", threads, 1, 256);
  const core::PointSpec spec = resolve(keywords);
  std::vector<core::TrialResult> results;
  {
    py::gil_scoped_release release;
    results = cli::run_point_trials(core::prepare_point(spec), seed, point_index, trials, threads);
  }
  std::vector<std::int64_t> indices(static_cast<std::size_t>(trials));
  for (std::int64_t i = 0; i < trials; ++i) indices[static_cast<std::size_t>(i)] = i;
  return trial_columns(indices, results);
}

/// Trial `trial`'s time series: the columns of `bikeofc trial --trace` and its result.
py::dict trace(const py::dict& keywords, std::uint64_t seed, std::uint64_t point_index,
               std::int64_t trial) {
  require_range("trace_trial", trial, 0, 1000000);
  const core::PointSpec spec = resolve(keywords);
  std::vector<core::TraceSample> samples;
  core::TrialResult result;
  {
    py::gil_scoped_release release;
    const core::PreparedPoint point = core::prepare_point(spec);
    result = core::run_trial_traced(point, {seed, point_index, static_cast<std::uint64_t>(trial)},
                                    samples);
  }
  const std::vector<std::string>& columns = cli::trace_columns();
  py::array_t<double> data(
      {static_cast<py::ssize_t>(samples.size()), static_cast<py::ssize_t>(columns.size())});
  auto cells = data.mutable_unchecked<2>();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const core::TraceSample& s = samples[k];
    const auto row = static_cast<py::ssize_t>(k);
    py::ssize_t c = 0;
    cells(row, c++) = s.time;
    for (int i = 0; i < 6; ++i) cells(row, c++) = s.state(i);
    for (int i = 0; i < 6; ++i) cells(row, c++) = s.estimate(i);
    cells(row, c++) = s.input(0);
    cells(row, c++) = s.input(1);
    cells(row, c++) = s.curvature;
    cells(row, c++) = s.cog_lean;
  }
  py::dict out;
  out["columns"] = columns;
  out["data"] = data;
  const std::int64_t index = trial;
  out["result"] = trial_columns(std::span(&index, 1), std::span(&result, 1));
  return out;
}

/// The point's stability analysis: the fields a stability experiment stores for it
/// (`results ID` of a "kind": "stability" experiment).
py::object stability(const py::dict& keywords) {
  const core::PointSpec spec = resolve(keywords);
  core::PointStability analysis;
  {
    py::gil_scoped_release release;
    analysis = core::point_stability(spec);
  }
  nlohmann::ordered_json row;
  cli::add_json_fields(row, std::optional(analysis.sampled));
  cli::add_json_fields(row, analysis.continuous);
  row["motor_intervals"] = analysis.sampled.motor_intervals;
  row["sensory_intervals"] = analysis.sampled.sensory_intervals;
  return to_python(row);
}

template <class Matrix>
py::array_t<double> array_of(const Matrix& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto cells = out.template mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) cells(i, j) = m(i, j);
  return out;
}

/// The OFC's LQG design at the point (`bikeofc model --json`'s matrices).
py::dict model(const py::dict& keywords) {
  const core::PointSpec spec = resolve(keywords);
  if (spec.controller.kind() != core::ControllerKind::ofc)
    throw cli::UsageError("controller = '" + std::string(core::to_string(spec.controller.kind())) +
                          "': bikeofc.model gives the OFC's internal model and LQG design, which "
                          "only controller 'ofc' has");
  core::LqgDesign d;
  {
    py::gil_scoped_release release;
    d = core::design_lqg(spec);
  }
  py::dict out;
  out["model"] = core::to_string(spec.model.kind);
  out["speed"] = spec.model.speed;
  out["model_speed"] = spec.model.speed * spec.controller.speed_fraction;
  out["control_interval"] = spec.trial.control_interval();
  out["A"] = array_of(d.A);
  out["B"] = array_of(d.B);
  out["Ah"] = array_of(d.Ah);
  out["Bh"] = array_of(d.Bh);
  out["Sigma_h"] = array_of(d.Sigma_h);
  out["Psi_h"] = array_of(d.Psi_h);
  out["Q"] = array_of(d.Q);
  out["R"] = array_of(d.R);
  out["P"] = array_of(d.P);
  out["lqr_gain"] = array_of(d.lqr_gain);
  out["S"] = array_of(d.S);
  out["kalman_gain"] = array_of(d.kalman_gain);
  out["lqr_dare_residual"] = d.lqr_residual;
  out["kalman_dare_residual"] = d.kalman_residual;
  return out;
}

/// The uncontrolled plant's eigenvalues at each speed (`bikeofc eigen`), the point's model
/// from the keywords, the BDP's bicycle "bdp" or "meijaard2007"; `bicycle_only`: the BDP's bicycle
/// alone (`--no-upper-body`).
py::dict eigen(const py::dict& keywords, const std::vector<double>& speeds,
               const std::string& bicycle, bool bicycle_only) {
  const core::PointSpec spec = resolve(keywords);
  if (bicycle_only && spec.model.kind != core::ModelKind::bdp)
    throw cli::UsageError(
        "upper_body = False: only for model 'bdp' (the SDP has no separate "
        "bicycle)");
  if (speeds.empty()) throw cli::UsageError("speeds: no speeds");
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    if (!(speeds[i] >= 0 && speeds[i] <= 20))
      throw cli::UsageError("speeds: every speed must be in [0, 20] m/s");
    if (i > 0 && !(speeds[i] > speeds[i - 1])) throw cli::UsageError("speeds: speeds must ascend");
  }
  core::ModelSpec model = spec.model;
  if (bicycle == "meijaard2007")
    model.bdp.bicycle = core::BenchmarkDesignParameters::meijaard2007();
  const auto spectrum = [&](double speed) {
    return bicycle_only ? core::bicycle_spectrum(model, speed) : core::plant_spectrum(model, speed);
  };
  std::vector<core::Spectrum> spectra;
  std::vector<core::StabilityChange> changes;
  {
    py::gil_scoped_release release;
    for (double speed : speeds) spectra.push_back(spectrum(speed));
    changes = core::stability_changes(spectrum, speeds);
  }
  py::array_t<std::complex<double>> values(
      {static_cast<py::ssize_t>(speeds.size()), static_cast<py::ssize_t>(spectra.front().size())});
  auto cells = values.mutable_unchecked<2>();
  for (std::size_t i = 0; i < spectra.size(); ++i)
    for (std::size_t k = 0; k < spectra[i].size(); ++k)
      cells(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = spectra[i][k];
  py::list change_rows;
  for (const auto& change : changes) {
    py::dict row;
    row["speed"] = change.speed;
    row["stabilising"] = change.stabilising;
    row["oscillatory"] = change.oscillatory;
    change_rows.append(row);
  }
  py::dict out;
  out["eigenvalues"] = values;
  out["changes"] = change_rows;
  return out;
}

}  // namespace

void bind_points(py::module_& module) {
  module.def("parameters", &parameters);
  module.def("resolve", [](const py::dict& keywords) {
    const core::PointSpec spec = resolve(keywords);
    py::dict out;
    for (const core::Parameter& p : core::parameters()) {
      if (p.shorthand || !p.applies_to(spec)) continue;
      out[py::str(std::string(p.name))] =
          p.is_numeric() ? py::object(py::float_(p.get_number(spec)))
                         : py::object(py::str(std::string(p.get_choice(spec))));
    }
    return out;
  });
  module.def("run_trials", &run_trials, py::arg("keywords"), py::arg("trials"), py::arg("seed"),
             py::arg("point"), py::arg("threads"));
  module.def("trace", &trace, py::arg("keywords"), py::arg("seed"), py::arg("point"),
             py::arg("trial"));
  module.def("stability", &stability, py::arg("keywords"));
  module.def("model", &model, py::arg("keywords"));
  module.def("eigen", &eigen, py::arg("keywords"), py::arg("speeds"), py::arg("bicycle"),
             py::arg("bicycle_only"));
  module.def("lane_width", &core::trial_lane_width);
}

}  // namespace bikeofc::python
