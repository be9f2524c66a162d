// `bikeofc submit SPEC.json [--deployment NAME] [--domain N] [--new]`: validates the spec, sends
// it to the deployment's coordinator (protocol/deployment.hpp: how the deployment is found),
// waits for its acknowledgement and prints the experiment ids (one per line; with
// --format json one object, {"experiments": [ids], "already_done": [ids], "continued": [ids]}).
// Resume, never redo: an experiment of the same spec (hash and core version) that the
// coordinator holds is the answer instead of a duplicate: done, "already done: experiment N"
// and its per-point table (when the coordinator's database is on this host); unfinished, the
// coordinator continues it. --new stores fresh copies. A bad spec
// exits 2 before anything is sent; a spec the coordinator refuses (it validates again)
// exits 2 with its message.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment_options.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace bikeofc::cli {

std::string read_spec_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw UsageError("cannot read " + path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

void register_submit_command(CLI::App& app) {
  struct Options {
    std::string spec_path;
    protocol::DeploymentOptions deployment;
    double timeout = 20.0;
    bool skip_local_check = false;
    bool fresh = false;  // --new
    std::string format = "table";
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("submit", "Submit an experiment spec to a running coordinator");
  command->add_option("SPEC", options->spec_path, "Experiment spec (JSON)")->required();
  protocol::add_deployment_options(*command, options->deployment);
  command->add_option("--timeout", options->timeout, "Seconds to wait for the coordinator")
      ->check(CLI::Range(0.1, 86400.0));
  add_format_option(*command, options->format, {"table"},
                    "one object, {\"experiments\": [ids], \"already_done\": [ids], "
                    "\"continued\": [ids]}");
  command->add_flag("--new", options->fresh,
                    "Store fresh copies even where the coordinator holds an experiment of the same "
                    "spec (same spec hash and core version), which is otherwise the answer: done, "
                    "\"already done: experiment N\" and its results; unfinished, continued");
  // Testing only: lets the tests check that the coordinator validates what it receives.
  command->add_flag("--testing-skip-local-check", options->skip_local_check)->group("");
  command->callback([options] {
    const std::string text = read_spec_file(options->spec_path);
    if (!options->skip_local_check) spec::parse_spec_text(text);  // throws SpecInvalid: exit 2
    protocol::CoordinatorClient client(protocol::resolve_deployment(options->deployment));
    const protocol::Reply reply = client.call(
        protocol::RequestKind::submit, options->fresh ? protocol::kSubmitFreshCopies : 0, text,
        std::chrono::milliseconds(static_cast<long long>(options->timeout * 1000)));
    if (reply.status == protocol::ReplyStatus::invalid) {
      throw std::invalid_argument("the coordinator refused the spec:\n" + reply.message);
    }
    if (reply.status != protocol::ReplyStatus::ok)
      throw std::runtime_error("coordinator: " + reply.message);
    const nlohmann::json answer = nlohmann::json::parse(reply.text);
    const nlohmann::json none = nlohmann::json::array();
    const nlohmann::json& already_done =
        answer.contains("already_done") ? answer["already_done"] : none;
    const nlohmann::json& continued = answer.contains("continued") ? answer["continued"] : none;
    if (is_json_format(options->format)) {
      std::cout << nlohmann::json{{"experiments", answer.at("experiments")},
                                  {"already_done", already_done},
                                  {"continued", continued}}
                       .dump()
                << "\n";
      return;
    }
    const std::string database = answer.value("database", "");
    for (const auto& id : answer.at("experiments")) {
      const auto experiment = id.get<std::int64_t>();
      const auto is = [&](const nlohmann::json& list) {
        return std::find(list.begin(), list.end(), id) != list.end();
      };
      if (is(continued)) {
        std::cerr << "bikeofc submit: continuing experiment " << experiment
                  << " of the same spec (--new stores a fresh copy)\n";
      }
      if (!is(already_done)) {
        std::cout << experiment << "\n";
        continue;
      }
      // Its results are the answer: printed when the coordinator's database is on this host.
      std::cout << "already done: experiment " << experiment << "\n" << std::flush;
      std::error_code error;
      if (!database.empty() && std::filesystem::exists(database, error)) {
        print_stored_results(experiment, database);
      } else {
        std::cerr << "bikeofc submit: its results: `bikeofc results " << experiment
                  << " --db FILE` on the coordinator's host (" << database
                  << "); --new stores a fresh copy\n";
      }
    }
  });
}

}  // namespace bikeofc::cli
