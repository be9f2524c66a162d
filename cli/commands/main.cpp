// bikeofc: the command line of the bicycle balance-control experiment service.
// Exit codes: exit_codes.hpp (the table that --help and the man page print).

#include <iostream>
#include <string>
#include <vector>

#include "bikeofc/core/build_info.hpp"
#include "bikeofc/protocol/finite_options.hpp"
#include "bikeofc/protocol/messages.hpp"
#include "bikeofc/protocol/version_text.hpp"
#include "command_suggestions.hpp"
#include "commands.hpp"
#include "shell_completion.hpp"

namespace {

/// The sections of `bikeofc --help`: what a newcomer does first, then by the data they read.
void group_commands(CLI::App& app) {
  const struct {
    const char* group;
    std::vector<const char*> commands;
  } groups[] = {
      {"Sweeps (the main job)",
       {"run", "resume", "check", "results", "plot", "experiments", "compare"}},
      {"A coordinator and its workers (over DDS)",
       {"submit", "status", "cancel", "workers", "dashboard"}},
      {"One point, in process", {"model", "eigen", "trial", "stability", "boundary", "plot-trace"}},
      {"Reference", {"conventions", "completion"}},
  };
  for (const auto& [group, commands] : groups) {
    for (CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
      for (const char* name : commands) {
        if (command->get_name() == name) command->group(group);
      }
    }
  }
}

/// Examples under each main command's help (and in its man page's EXAMPLES).
void add_examples(CLI::App& app) {
  const struct {
    const char* command;
    const char* examples;
  } examples[] = {
      {"run",
       "  bikeofc run schemas/examples/quick.json --db quick.db\n"
       "  bikeofc run schemas/examples/maris2023/all.json --db paper.db --workers 8\n"
       "  bikeofc run spec.json --db quick.db --format json   # summaries, one JSON array"},
      {"check",
       "  bikeofc check schemas/examples/maris2023/all.json\n"
       "  bikeofc check spec.json --workers 64 --format json"},
      {"results",
       "  bikeofc results 1 --db quick.db\n"
       "  bikeofc results 1 --db quick.db --format csv > points.csv\n"
       "  bikeofc results 1 --db quick.db --trials --format jsonl   # one trial a line"},
      {"plot",
       "  bikeofc plot 1 --db quick.db --out fig.pdf --size column\n"
       "  bikeofc plot 1 --db quick.db --out fig.png --caption\n"
       "  bikeofc plot 2 --db maps.db --out map.svg --size 17x12cm"},
      {"experiments", "  bikeofc experiments --db paper.db --format json"},
      {"status",
       "  bikeofc status --db paper.db\n"
       "  bikeofc status 3 --deployment lab --format json"},
      {"trial",
       "  bikeofc trial --model sdp --trials 100 --threads 2\n"
       "  bikeofc trial --model bdp --noise 0.1944 --format json"},
      {"compare", "  bikeofc compare 1:0 1:4 --db quick.db"},
      {"submit", "  bikeofc submit spec.json --deployment lab"},
      {"plot-trace",
       "  bikeofc trial --model sdp --trace trial.csv && bikeofc plot-trace trial.csv --out t.pdf"},
  };
  for (const auto& [name, text] : examples) {
    for (CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
      if (command->get_name() == name) command->footer(std::string("Examples:\n") + text);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bikeofc::cli;
  CLI::App app{"bikeofc: Monte-Carlo experiments on models of human bicycle balance control"};
  app.require_subcommand(1);
  app.footer(exit_code_table());
  app.set_version_flag("--version", bikeofc::protocol::version_text("bikeofc"));
  app.set_help_all_flag("--help-all", "Print the help of every command");
  app.fallthrough(false);
  // In the order of --help's groups (group_commands): sweeps first.
  register_run_command(app);
  register_check_command(app);
  register_results_command(app);
  register_plot_command(app);
  register_experiments_command(app);
  register_compare_command(app);
  register_submit_command(app);
  register_status_command(app);
  register_cancel_command(app);
  register_workers_command(app);
  register_dashboard_command(app);
  register_model_command(app);
  register_eigen_command(app);
  register_trial_command(app);
  register_stability_command(app);
  register_boundary_command(app);
  register_plot_trace_command(app);
  register_conventions_command(app);
  register_completion_command(app);  // last: it lists those above
  bikeofc::protocol::refuse_non_finite_numbers(app);
  group_commands(app);
  add_examples(app);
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
  } catch (const CLI::ExtrasError& error) {
    if (const std::string unknown = unknown_option_message(app, argc, argv); !unknown.empty()) {
      std::cerr << unknown << "\n";
    } else {
      app.exit(error);
    }
    return static_cast<int>(ExitCode::usage);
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
