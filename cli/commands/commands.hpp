#pragma once
// The subcommands of `bikeofc`, one file each. Every register_* adds its subcommand to the
// app and sets its callback; errors in a callback are reported as exceptions (bad usage as
// UsageError, usage_error.hpp).

#include <CLI/CLI.hpp>
#include <string>

#include "exit_codes.hpp"
#include "usage_error.hpp"

namespace bikeofc::cli {

void register_model_command(CLI::App& app);
void register_eigen_command(CLI::App& app);
void register_trial_command(CLI::App& app);
void register_stability_command(CLI::App& app);
void register_boundary_command(CLI::App& app);
void register_plot_trace_command(CLI::App& app);
void register_plot_command(CLI::App& app);
void register_conventions_command(CLI::App& app);
// Read-only queries of the result database (no DDS).
void register_results_command(CLI::App& app);
void register_experiments_command(CLI::App& app);
void register_compare_command(CLI::App& app);
// The runner (run and resume, submit, status, cancel, workers: the coordinator and workers over
// DDS).
void register_run_command(CLI::App& app);
void register_check_command(CLI::App& app);
void register_submit_command(CLI::App& app);
void register_status_command(CLI::App& app);
void register_cancel_command(CLI::App& app);
void register_workers_command(CLI::App& app);
void register_dashboard_command(CLI::App& app);
/// `bikeofc resume ID --deployment NAME`: the resume request to a service coordinator
/// (resume_on_deployment.cpp).
void resume_on_deployment(const std::string& deployment, std::int64_t id, double timeout_seconds);
/// The per-point table of one stored experiment, as `bikeofc results ID --db FILE` prints it
/// (this executable, run as a child writing to our stdout; run_command.cpp). @throws
/// std::runtime_error if it fails.
void print_stored_results(std::int64_t id, const std::string& database_path);
/// The text of a spec file. @throws UsageError if it cannot be read (submit_command.cpp).
std::string read_spec_file(const std::string& path);

}  // namespace bikeofc::cli
