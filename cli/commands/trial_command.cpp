// `bikeofc trial`: closed-loop trials of one point, run in process on a few threads, through
// the batched kernel a worker runs (point_trials.hpp).

#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "bikeofc/core/trial.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "point_options.hpp"
#include "point_trials.hpp"
#include "record_output.hpp"
#include "trace_csv.hpp"

namespace bikeofc::cli {
namespace {

struct TrialCommandOptions {
  PointOptions point;
  std::uint64_t seed = 1;
  std::uint64_t point_index = 0;
  std::int64_t trials = 1;
  int threads = 1;
  std::string format = "table";
  std::string trace_file;
};

nlohmann::json to_json(std::int64_t trial, const core::TrialResult& r) {
  return {{"trial", trial},
          {"skid", r.skid},
          {"fell", r.fell},
          {"skid_time", r.skid_time ? nlohmann::json(*r.skid_time) : nlohmann::json(nullptr)},
          {"rms_cog_lean", r.rms_cog_lean},
          {"max_curvature", r.max_curvature},
          {"max_steer_rate", r.max_steer_rate},
          {"rms_steer", r.rms_steer},
          {"rms_upper_lean", r.rms_upper_lean},
          {"balance_metric",
           r.balance_metric ? nlohmann::json(*r.balance_metric) : nlohmann::json(nullptr)},
          {"intervals", r.intervals}};
}

void run(const TrialCommandOptions& options) {
  const core::PreparedPoint point = core::prepare_point(resolve_point(options.point));
  const std::vector<core::TrialResult> results =
      run_point_trials(point, options.seed, options.point_index, options.trials, options.threads);
  if (!options.trace_file.empty()) {
    // The traced run gives the same result as the untraced one (a tested invariant).
    std::vector<core::TraceSample> trace;
    core::run_trial_traced(point, {options.seed, options.point_index, 0}, trace);
    write_trace_csv(options.trace_file, trace);
  }

  if (is_json_format(options.format)) {
    nlohmann::json rows = nlohmann::json::array();
    for (std::int64_t i = 0; i < options.trials; ++i)
      rows.push_back(to_json(i, results[static_cast<std::size_t>(i)]));
    print_json_rows(rows, options.format, std::cout);
    return;
  }
  std::cout << std::setw(6) << "trial" << std::setw(6) << "skid" << std::setw(6) << "fell"
            << std::setw(11) << "skid_time" << std::setw(14) << "rms_cog_lean" << std::setw(15)
            << "max_curvature" << std::setw(16) << "max_steer_rate"
            << "\n";
  std::int64_t skids = 0;
  for (std::int64_t i = 0; i < options.trials; ++i) {
    const core::TrialResult& r = results[static_cast<std::size_t>(i)];
    skids += r.skid ? 1 : 0;
    char line[160];
    std::snprintf(line, sizeof line, "%6lld%6s%6s%11s%14.6f%15.6f%16.6f\n",
                  static_cast<long long>(i), bool_text(r.skid), bool_text(r.fell),
                  r.skid_time ? std::to_string(*r.skid_time).substr(0, 7).c_str() : "-",
                  r.rms_cog_lean, r.max_curvature, r.max_steer_rate);
    std::cout << line;
  }
  std::cout << skids << " of " << options.trials << " trials skidded ("
            << 100.0 * static_cast<double>(skids) / static_cast<double>(options.trials) << "%)\n";
}

}  // namespace

void register_trial_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "trial", "Run closed-loop trials of one point and print per-trial results");
  auto options = std::make_shared<TrialCommandOptions>();
  add_point_options(*command, options->point);
  command->add_option("--seed", options->seed, "Experiment seed")->capture_default_str();
  command->add_option("--point", options->point_index, "Sweep point index of the random streams")
      ->capture_default_str();
  command->add_option("--trials", options->trials, "Number of trials, in [1, 1000000]")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000}))
      ->capture_default_str();
  command->add_option("--threads", options->threads, "Threads, in [1, 256]")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  add_format_option(*command, options->format, {"table"}, "an array, one object per trial");
  command->add_option("--trace", options->trace_file,
                      "Write the time series of trial 0 (t, states, estimate, inputs, curvature, "
                      "CoG lean) to this CSV file");
  command->callback([options] { run(*options); });
}

}  // namespace bikeofc::cli
