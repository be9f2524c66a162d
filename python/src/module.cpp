// bikeofc._bikeofc: the native half of the Python package (python/bikeofc/). This unit
// holds the module, its two exceptions, the JSON-to-Python conversion and the read-only
// result database; point_functions.cpp the single points. Every row is the JSON value that
// `bikeofc results`, `experiments` and `compare` print (cli/report/result_rows.hpp and its
// siblings, the library bikeofc_cli_results), converted value for value, so that a
// DataFrame holds the numbers the command line prints.

#include <pybind11/stl.h>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "bikeofc/core/build_info.hpp"
#include "bikeofc/core/parameter_registry.hpp"
#include "bikeofc/kinds/report_kinds.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "module_parts.hpp"
#include "point_comparison.hpp"
#include "record_output.hpp"
#include "result_rows.hpp"
#include "usage_error.hpp"

namespace py = pybind11;

namespace bikeofc::python {
namespace {

template <class Json>
py::object json_to_python(const Json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.template get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.template get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.template get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : value) list.append(json_to_python(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = json_to_python(item);
      return dict;
    }
    case nlohmann::json::value_t::binary:
      break;
  }
  throw std::runtime_error("a JSON value of a type the module does not convert");
}

/// Rows of one shape as {"columns": [...], "data": [[...], ...]}: pandas.DataFrame(data,
/// columns=columns). The columns come from `shape` (a row of the same kind), so that a table
/// without rows still has them.
py::dict table_of(const std::vector<nlohmann::ordered_json>& rows,
                  const nlohmann::ordered_json& shape) {
  py::list columns;
  for (const auto& [key, value] : shape.items()) columns.append(py::str(key));
  py::list data;
  for (const auto& row : rows) {
    py::list values;
    for (const auto& [key, value] : shape.items())
      values.append(row.contains(key) ? json_to_python(row[key]) : py::none());
    data.append(std::move(values));
  }
  py::dict table;
  table["columns"] = std::move(columns);
  table["data"] = std::move(data);
  return table;
}

/// A result database opened read-only: never created, never written, so that reading it
/// while a coordinator or `bikeofc run` writes is safe (SQLite's WAL gives each query a
/// consistent snapshot). One connection, used by one thread at a time.
class Database {
 public:
  explicit Database(std::string path)
      : path_(std::move(path)),
        store_(std::make_unique<storage::ResultStore>(path_, storage::OpenMode::read_only)) {}

  const std::string& path() const { return path_; }

  /// The rows of `bikeofc experiments --format json`.
  py::list experiments() {
    std::vector<storage::ExperimentRow> rows;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      rows = store_->reported_experiments();  // interrupted as `experiments` shows it
    }
    py::list list;
    for (const auto& row : rows) list.append(experiment_json(row));
    return list;
  }

  py::object experiment(std::int64_t id) { return experiment_json(find(id)); }

  /// `results ID --format json` of a trials or threshold experiment's points.
  py::dict points(std::int64_t id) {
    const storage::ExperimentRow experiment = find(id);
    require_trials(experiment, "points");
    std::vector<storage::PointSummary> summaries;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      summaries = store_->point_summaries(id);
    }
    std::vector<nlohmann::ordered_json> rows;
    for (const auto& s : summaries) rows.push_back(cli::point_summary_json(experiment.axes, s));
    return table_of(rows, cli::point_summary_json(experiment.axes, {}));
  }

  /// `results ID --trials --format json`: each trial with its point's swept values.
  py::dict trials(std::int64_t id, std::optional<std::int64_t> point) {
    const storage::ExperimentRow experiment = find(id);
    require_trials(experiment, "trials");
    if (spec::stores_summaries(experiment.computation)) {
      throw cli::UsageError("trials: " + describe(experiment) +
                            " stores summaries (\"store\": \"summary\"); it has no per-trial "
                            "rows: points() gives its aggregates");
    }
    std::vector<storage::StoredTrial> trials;
    std::vector<storage::PointSummary> summaries;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      trials = store_->trials(id, point);
      summaries = store_->point_summaries(id);
    }
    std::map<std::int64_t, const nlohmann::json*> values;
    for (const auto& s : summaries) values[s.point] = &s.values;
    std::vector<nlohmann::ordered_json> rows;
    rows.reserve(trials.size());
    for (const auto& t : trials) {
      const auto found = values.find(t.point);
      rows.push_back(
          trial_row(experiment.axes, found == values.end() ? nullptr : found->second, t));
    }
    return table_of(rows, trial_row(experiment.axes, nullptr, {}));
  }

  /// The rows of a kind's own table (ReportKind's kPythonTable: stability(), thresholds(),
  /// boundaries()), `results ID --format json`'s.
  template <class Kind>
  py::dict kind_table(std::int64_t id) {
    const storage::ExperimentRow experiment = find(id);
    const bool of_kind =
        std::visit([]<class Other>(const Other&) { return std::is_same_v<Other, Kind>; },
                   experiment.computation);
    if (!of_kind)
      throw cli::UsageError(describe(experiment) + " is not a " + std::string(Kind::kName) +
                            " experiment");
    cli::KindTable table;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      table = cli::ReportKind<Kind>::python_table(*store_, experiment);
    }
    return table_of(table.rows, table.shape);
  }

  /// Every point of a trials or stability experiment with every parameter it ran with (those
  /// of its controller; the shorthands noise and subject left out, their parts are in): the
  /// points table's parameter columns, from the spec's expansion as the store wrote them.
  py::dict point_parameters(std::int64_t id) {
    const storage::ExperimentRow experiment = find(id);
    const bool lists_its_points =
        std::visit([]<class Kind>(const Kind&) { return cli::ReportKind<Kind>::kListsItsPoints; },
                   experiment.computation);
    if (!lists_its_points)
      throw cli::UsageError("parameters: " + describe(experiment) +
                            " has no points of its own to list (a trials or stability "
                            "experiment has)");
    const spec::ExperimentSpec spec =
        spec::parse_experiment(nlohmann::json::parse(experiment.spec_json));
    std::vector<nlohmann::ordered_json> rows;
    nlohmann::ordered_json shape;
    shape["point"] = nullptr;
    for (std::int64_t i = 0; i < spec.point_count(); ++i) {
      const spec::SweepPoint point = spec.point(i);
      nlohmann::ordered_json row;
      row["point"] = i;
      for (const core::Parameter& p : core::parameters()) {
        if (p.shorthand || !p.applies_to(point.point)) continue;
        const std::string name(p.name);
        if (p.is_numeric()) {
          row[name] = cli::json_number(p.get_number(point.point));
        } else {
          row[name] = std::string(p.get_choice(point.point));
        }
        shape[name] = nullptr;
      }
      rows.push_back(std::move(row));
    }
    return table_of(rows, shape);
  }

  py::object failed_jobs(std::int64_t id) {
    find(id);
    std::vector<storage::FailedJob> jobs;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      jobs = store_->failed_jobs(id);
    }
    return json_to_python(storage::failed_jobs_json(jobs));
  }

  /// `bikeofc compare A B --format json`: A and B are "EXPERIMENT:POINT".
  py::object compare(const std::string& a, const std::string& b, double confidence) {
    if (!(confidence >= 0.5 && confidence <= 0.9999))
      throw cli::UsageError("confidence = " + std::to_string(confidence) +
                            ": must be in [0.5, 0.9999]");
    nlohmann::ordered_json row;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      const cli::ComparedPoint first = cli::read_compared_point(*store_, a, path_);
      const cli::ComparedPoint second = cli::read_compared_point(*store_, b, path_);
      row = comparison_json(first, second, cli::compare_points(first, second, confidence),
                            confidence);
    }
    return json_to_python(row);
  }

 private:
  storage::ExperimentRow find(std::int64_t id) {
    std::optional<storage::ExperimentRow> row;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      row = store_->experiment(id);
    }
    if (!row)
      throw cli::UsageError("experiment: no experiment " + std::to_string(id) + " in '" + path_ +
                            "'");
    return *row;
  }

  static std::string describe(const storage::ExperimentRow& experiment) {
    return "experiment " + std::to_string(experiment.id) + " (\"" + experiment.name + "\", kind " +
           spec::kind_name(experiment.computation) + ")";
  }

  static void require_trials(const storage::ExperimentRow& experiment, const char* what) {
    std::visit(
        [&]<class Kind>(const Kind&) {
          using Report = cli::ReportKind<Kind>;
          if constexpr (!Report::kHasTrials) {
            static_assert(Report::kPythonTable != nullptr,
                          "a kind without trials has its results in a Python table of its own");
            throw cli::UsageError(std::string(what) + ": " + describe(experiment) +
                                  " has no trials; its results are in " + Report::kPythonTable +
                                  "()");
          }
        },
        experiment.computation);
  }

  static py::object experiment_json(const storage::ExperimentRow& e) {
    // The keys of `bikeofc experiments --format json` (experiments_command.cpp).
    nlohmann::json row = storage::progress_json(e);
    row["core_version"] = e.core_version;
    row["spec_hash"] = e.spec_hash;
    row["axes"] = e.axes;
    py::dict dict(json_to_python(row));
    dict["seed"] = py::int_(e.seed);
    dict["spec"] = py::str(e.spec_json);
    return dict;
  }

  // As results_command.cpp's print_trials prints a trial in JSON.
  static nlohmann::ordered_json trial_row(const std::vector<std::string>& axes,
                                          const nlohmann::json* values,
                                          const storage::StoredTrial& t) {
    nlohmann::ordered_json row;
    row["point"] = t.point;
    for (const auto& axis : axes) {
      row[axis] = values && values->contains(axis) ? nlohmann::ordered_json((*values)[axis])
                                                   : nlohmann::ordered_json(nullptr);
    }
    row["trial"] = t.trial;
    row["seed"] = t.seed;
    cli::add_json_fields(row, std::optional(t.result));
    row["worker"] = t.worker;
    row["run_seconds"] = cli::json_number(t.run_seconds);
    row["core_version"] = t.core_version;
    return row;
  }

  // As compare_command.cpp prints a comparison in JSON.
  static nlohmann::ordered_json comparison_json(const cli::ComparedPoint& a,
                                                const cli::ComparedPoint& b,
                                                const cli::PointComparison& c, double confidence) {
    using cli::json_number;
    nlohmann::ordered_json row;
    row["a"] = {
        {"experiment", a.experiment.id}, {"point", a.point.index}, {"values", a.point.values}};
    row["b"] = {
        {"experiment", b.experiment.id}, {"point", b.point.index}, {"values", b.point.values}};
    row["paired"] = c.paired;
    if (!c.paired) row["unpaired_because"] = c.unpaired_because;
    row["confidence"] = confidence;
    row["trials_a"] = c.trials_a;
    row["trials_b"] = c.trials_b;
    row["skids_a"] = c.skids_a;
    row["skids_b"] = c.skids_b;
    row["skid_difference"] = json_number(c.skid_difference());
    row["skid_difference_low"] = json_number(c.skid_interval.low);
    row["skid_difference_high"] = json_number(c.skid_interval.high);
    row["skid_method"] = c.skid_method();
    if (c.paired) {
      row["discordant_a_only"] = c.counts.first_only;
      row["discordant_b_only"] = c.counts.second_only;
      row["mcnemar_exact_p"] = json_number(c.mcnemar_p);
    }
    for (const cli::MeasureComparison& m : c.measures) {
      row[m.name + "_mean_a"] = json_number(m.mean_a);
      row[m.name + "_mean_b"] = json_number(m.mean_b);
      row[m.name + "_difference"] = json_number(m.difference.difference);
      row[m.name + "_difference_low"] = json_number(m.difference.interval.low);
      row[m.name + "_difference_high"] = json_number(m.difference.interval.high);
    }
    row["mean_method"] = c.mean_method();
    row["steady_count"] = c.steady;
    return row;
  }

  std::string path_;
  std::unique_ptr<storage::ResultStore> store_;
  std::mutex mutex_;
};

}  // namespace

py::object to_python(const nlohmann::ordered_json& value) { return json_to_python(value); }
py::object to_python(const nlohmann::json& value) { return json_to_python(value); }

void bind_database(py::module_& module) {
  py::class_<Database> database(module, "Database");
  database.def(py::init<std::string>(), py::arg("path"))
      .def_property_readonly("path", &Database::path)
      .def("experiments", &Database::experiments)
      .def("experiment", &Database::experiment, py::arg("id"))
      .def("points", &Database::points, py::arg("id"))
      .def("trials", &Database::trials, py::arg("id"), py::arg("point") = py::none());
  // Each kind's own table, as the kind names it (stability, thresholds, boundaries), and the
  // list of them with their docstrings, from which _database.py gives bikeofc.Experiment its
  // methods of the same names.
  py::list kind_tables;
  spec::for_each_kind([&]<class Kind>(std::type_identity<Kind>) {
    using Report = cli::ReportKind<Kind>;
    if constexpr (Report::kPythonTable != nullptr) {
      database.def(Report::kPythonTable, &Database::kind_table<Kind>, py::arg("id"));
      kind_tables.append(py::make_tuple(Report::kPythonTable, Report::kPythonDoc));
    }
  });
  module.attr("kind_tables") = kind_tables;
  database.def("point_parameters", &Database::point_parameters, py::arg("id"))
      .def("failed_jobs", &Database::failed_jobs, py::arg("id"))
      .def("compare", &Database::compare, py::arg("a"), py::arg("b"), py::arg("confidence"));
}

}  // namespace bikeofc::python

namespace {

// The product's two kinds of error (cli/commands/exit_codes.hpp): bad input (exit code 2),
// raised as bikeofc.BadInput, a ValueError; any other failure (exit code 1) as
// bikeofc.Failure, a RuntimeError. Both are bikeofc.Error.
PyObject* bad_input_type = nullptr;
PyObject* failure_type = nullptr;

void translate(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const py::error_already_set&) {
    throw;
  } catch (const py::builtin_exception&) {
    throw;
  } catch (const bikeofc::cli::UsageError& e) {
    PyErr_SetString(bad_input_type, e.what());
  } catch (const std::invalid_argument& e) {  // a bad spec or value, as the CLI's main takes it
    PyErr_SetString(bad_input_type, e.what());
  } catch (const std::exception& e) {
    PyErr_SetString(failure_type, e.what());
  }
}

}  // namespace

PYBIND11_MODULE(_bikeofc, module) {
  module.doc() = "The native half of the bikeofc package: use `import bikeofc`.";
  py::object error = py::exception<std::exception>(module, "Error", PyExc_Exception);
  bad_input_type = py::exception<std::invalid_argument>(
                       module, "BadInput", py::make_tuple(error, py::handle(PyExc_ValueError)))
                       .release()
                       .ptr();
  failure_type = py::exception<std::runtime_error>(
                     module, "Failure", py::make_tuple(error, py::handle(PyExc_RuntimeError)))
                     .release()
                     .ptr();
  error.release();
  py::register_exception_translator(&translate);
  module.attr("core_version") = bikeofc::core::core_version();
  module.attr("core_semantic_version") = bikeofc::core::core_semantic_version();
  module.attr("build_flags") = bikeofc::core::build_flags();
  bikeofc::python::bind_database(module);
  bikeofc::python::bind_points(module);
}
