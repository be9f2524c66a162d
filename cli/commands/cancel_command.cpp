// `bikeofc cancel ID [--deployment NAME] [--domain N]`: the deployment's coordinator stops
// assigning the experiment's jobs and marks it cancelled (results of jobs still running are
// dropped). Exit 2 when there is no such running experiment. --format json: one object,
// {"id", "status": "cancelled", "results", "results_done"}.

#include <iostream>
#include <nlohmann/json.hpp>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment_options.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "commands.hpp"
#include "json_output.hpp"

namespace bikeofc::cli {

void register_cancel_command(CLI::App& app) {
  struct Options {
    std::int64_t id = 0;
    protocol::DeploymentOptions deployment;
    double timeout = 20.0;
    std::string format = "table";
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("cancel", "Cancel a running experiment");
  command->add_option("ID", options->id, "Experiment id")->required()->check(CLI::PositiveNumber);
  protocol::add_deployment_options(*command, options->deployment);
  command->add_option("--timeout", options->timeout, "Seconds to wait for the coordinator")
      ->check(CLI::Range(0.1, 86400.0));
  add_format_option(*command, options->format, {"table"}, "one object");
  command->callback([options] {
    protocol::CoordinatorClient client(protocol::resolve_deployment(options->deployment));
    const protocol::Reply reply =
        client.call(protocol::RequestKind::cancel, options->id, "",
                    std::chrono::milliseconds(static_cast<long long>(options->timeout * 1000)));
    if (reply.status == protocol::ReplyStatus::invalid) throw UsageError(reply.message);
    if (reply.status != protocol::ReplyStatus::ok)
      throw std::runtime_error("coordinator: " + reply.message);
    const auto answer = nlohmann::json::parse(reply.text);
    namespace key = storage::progress_key;
    if (is_json_format(options->format)) {
      std::cout << nlohmann::json{{key::id, options->id},
                                  {key::status, "cancelled"},
                                  {key::results, answer.value(key::results, "results")},
                                  {key::results_done, answer.value(key::results_done, 0)}}
                       .dump()
                << "\n";
      return;
    }
    std::cout << "cancelled experiment " << options->id << " ("
              << answer.value(storage::progress_key::results_done, 0) << " "
              << answer.value(storage::progress_key::results, "results") << " done)\n";
  });
}

}  // namespace bikeofc::cli
