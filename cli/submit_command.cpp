// `bikeofc submit SPEC.json [--deployment NAME] [--domain N]`: validates the spec, sends it
// to the deployment's coordinator (protocol/deployment.hpp: how the deployment is found),
// waits for its acknowledgement and prints the experiment ids (one per line; with
// --format json one object, {"experiments": [ids]}). A bad spec
// exits 2 before anything is sent; a spec the coordinator refuses (it validates again)
// exits 2 with its message.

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
    std::string format = "table";
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("submit", "Submit an experiment spec to a running coordinator");
  command->add_option("SPEC", options->spec_path, "Experiment spec (JSON)")->required();
  protocol::add_deployment_options(*command, options->deployment);
  command->add_option("--timeout", options->timeout, "Seconds to wait for the coordinator")
      ->check(CLI::Range(0.1, 86400.0));
  add_format_option(*command, options->format, {"table"}, "one object, {\"experiments\": [ids]}");
  // Testing only: lets the tests check that the coordinator validates what it receives.
  command->add_flag("--testing-skip-local-check", options->skip_local_check)->group("");
  command->callback([options] {
    const std::string text = read_spec_file(options->spec_path);
    if (!options->skip_local_check) spec::parse_spec_text(text);  // throws SpecInvalid: exit 2
    protocol::CoordinatorClient client(protocol::resolve_deployment(options->deployment));
    const protocol::Reply reply =
        client.call(protocol::RequestKind::submit, 0, text,
                    std::chrono::milliseconds(static_cast<long long>(options->timeout * 1000)));
    if (reply.status == protocol::ReplyStatus::invalid) {
      throw std::invalid_argument("the coordinator refused the spec:\n" + reply.message);
    }
    if (reply.status != protocol::ReplyStatus::ok)
      throw std::runtime_error("coordinator: " + reply.message);
    const nlohmann::json answer = nlohmann::json::parse(reply.text);
    if (is_json_format(options->format)) {
      std::cout << nlohmann::json{{"experiments", answer.at("experiments")}}.dump() << "\n";
      return;
    }
    for (const auto& id : answer.at("experiments")) std::cout << id.get<std::int64_t>() << "\n";
  });
}

}  // namespace bikeofc::cli
