// `bikeofc resume ID --deployment NAME`: asks a deployment's running coordinator (a service,
// not the embedded one of `bikeofc resume ID --db FILE`) to resume a stored experiment:
// failed (a full disk, a foreign lock that outlasted the waits, the crash-loop breaker) or
// cancelled. The deployment is found as the other clients find it (its domain from
// BIKEOFC_DOMAIN or the deployment's environment file, protocol/deployment.hpp).

#include <iostream>
#include <nlohmann/json.hpp>

#include "bikeofc/protocol/coordinator_client.hpp"
#include "bikeofc/protocol/deployment.hpp"
#include "bikeofc/storage/experiment_progress.hpp"
#include "commands.hpp"

namespace bikeofc::cli {

void resume_on_deployment(const std::string& deployment, std::int64_t id, double timeout_seconds) {
  protocol::DeploymentChoice choice;
  choice.name = deployment;
  protocol::CoordinatorClient client(protocol::resolve_deployment(choice));
  const protocol::Reply reply =
      client.call(protocol::RequestKind::resume, id, "",
                  std::chrono::milliseconds(static_cast<long long>(timeout_seconds * 1000)));
  if (reply.status == protocol::ReplyStatus::invalid) throw UsageError(reply.message);
  if (reply.status != protocol::ReplyStatus::ok)
    throw std::runtime_error("coordinator: " + reply.message);
  const auto answer = nlohmann::json::parse(reply.text);
  namespace key = storage::progress_key;
  std::cout << "resumed experiment " << id << " on deployment " << deployment << " ("
            << answer.value(key::results_done, 0) << " of " << answer.value(key::results_total, 0)
            << " " << answer.value(key::results, "results") << " stored); `bikeofc status " << id
            << "` follows it\n";
}

}  // namespace bikeofc::cli
