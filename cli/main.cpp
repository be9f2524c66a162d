// bikeofc: the command line of the bicycle balance-control experiment service.
// Exit codes: exit_codes.hpp (the table that --help and the man page print).

#include <iostream>
#include <string>

#include "bikeofc/core/build_info.hpp"
#include "bikeofc/protocol/finite_options.hpp"
#include "bikeofc/protocol/messages.hpp"
#include "command_suggestions.hpp"
#include "commands.hpp"
#include "shell_completion.hpp"

int main(int argc, char** argv) {
  using namespace bikeofc::cli;
  CLI::App app{"bikeofc: Monte-Carlo experiments on models of human bicycle balance control"};
  app.require_subcommand(1);
  app.footer(exit_code_table());
  app.set_version_flag("--version", std::string("bikeofc ") +
                                        bikeofc::core::core_semantic_version() + "\ncore " +
                                        bikeofc::core::core_version() + "\nbuild flags " +
                                        bikeofc::core::build_flags() + "\nDDS protocol " +
                                        std::to_string(bikeofc::protocol::protocol_version));
  app.fallthrough(false);
  register_model_command(app);
  register_eigen_command(app);
  register_trial_command(app);
  register_stability_command(app);
  register_boundary_command(app);
  register_plot_trace_command(app);
  register_plot_command(app);
  register_conventions_command(app);
  register_results_command(app);
  register_experiments_command(app);
  register_compare_command(app);
  register_run_command(app);
  register_submit_command(app);
  register_status_command(app);
  register_cancel_command(app);
  register_workers_command(app);
  register_dashboard_command(app);
  register_completion_command(app);  // last: it lists those above
  bikeofc::protocol::refuse_non_finite_numbers(app);
  if (const std::string unknown = unknown_subcommand_message(app, argc, argv); !unknown.empty()) {
    std::cerr << unknown << "\n";
    return static_cast<int>(ExitCode::usage);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    app.exit(error);  // prints the message naming the option and the allowed range
    return static_cast<int>(ExitCode::usage);
  } catch (const UsageError& error) {
    std::cerr << "error: " << error.what() << "\n";
    return static_cast<int>(ExitCode::usage);
  } catch (const std::invalid_argument& error) {  // a bad spec (spec::SpecInvalid) or value
    std::cerr << "error: " << error.what() << "\n";
    return static_cast<int>(ExitCode::usage);
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return static_cast<int>(ExitCode::failure);
  }
  return static_cast<int>(exit_status());
}
