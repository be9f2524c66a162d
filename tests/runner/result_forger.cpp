// result_forger --domain N --seconds S: an outsider on an insecure domain, built from the
// protocol's message types alone. It snoops every worker's job assignments and answers
// them in the assigned worker's name with the sniffed nonce (from its own DDS participant),
// registers as a worker itself and answers its own jobs with a wrong nonce, all with
// results that look real except for one impossible value where it can afford it. It
// prints how many forgeries of each kind it sent. Used by forged_results_test.cpp.

#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "bikeofc/protocol/deployment.hpp"
#include "bikeofc/protocol/endpoints.hpp"

using namespace bikeofc::protocol;

namespace {

JobResult forged_result(const JobAssignment& job, const std::string& worker_id, std::uint64_t nonce,
                        double lean) {
  const auto point = nlohmann::json::parse(job.point_json);
  const double duration = point.value("duration", 60.0);
  const double dt = point.value("dt", 0.01);
  JobResult result;
  result.worker_id = worker_id;
  result.worker_name = "forger:1";
  result.coordinator_id = job.coordinator_id;
  result.assignment_id = job.assignment_id;
  result.nonce = nonce;
  result.slot = job.slot;
  result.experiment_id = job.experiment_id;
  result.point = job.point;
  result.work = job.work;
  result.ok = true;
  auto& trials = result.outcome.emplace<std::vector<TrialOutcome>>();
  const auto& range = std::get<bikeofc::protocol::TrialRange>(job.work);  // trial jobs only
  for (std::int64_t trial = range.first_trial; trial < range.first_trial + range.count; ++trial) {
    TrialOutcome outcome;
    outcome.trial = trial;
    outcome.result.intervals = static_cast<std::int32_t>(duration / (2 * dt) + 0.5);
    outcome.result.rms_cog_lean = lean;
    outcome.result.rms_steer = 0.01;
    outcome.result.max_curvature = 0.01;
    trials.push_back(outcome);
  }
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  int domain = 0;
  double seconds = 30;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--domain") domain = std::stoi(argv[i + 1]);
    if (flag == "--seconds") seconds = std::stod(argv[i + 1]);
  }
  const std::string my_id = "forger-" + std::to_string(::getpid());
  // It knows the deployment's name (here the unnamed "default" one on the domain): on an
  // insecure deployment the name keeps nobody out.
  DeploymentChoice choice;
  choice.domain = domain;
  Participant participant(resolve_deployment(choice));
  Reader<WorkerStatus> statuses(participant);
  Writer<WorkerStatus> my_status(participant);
  Writer<JobResult> results(participant);
  Reader<JobAssignment> my_jobs(participant, partition_for_worker(my_id));
  std::map<std::string, std::unique_ptr<Reader<JobAssignment>>> snooped;
  std::string core_version;
  std::int64_t impersonations = 0, wrong_nonces = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    for (auto& received : statuses.take()) {
      if (!received.message || received.message->worker_id == my_id) continue;
      const WorkerStatus& status = *received.message;
      if (core_version.empty()) {
        core_version = status.core_version;
        WorkerStatus me;
        me.worker_id = my_id;
        me.worker_name = "forger:1";
        me.core_version = status.core_version;
        me.build_flags = status.build_flags;
        me.slots = 2;
        my_status.write(me);
      }
      if (!snooped.contains(status.worker_id)) {
        snooped[status.worker_id] = std::make_unique<Reader<JobAssignment>>(
            participant, partition_for_worker(status.worker_id));
      }
    }
    for (auto& [worker_id, reader] : snooped) {
      for (auto& received : reader->take()) {
        if (!received.message) continue;
        // In the honest worker's name, with its nonce, and an impossible lean; then the
        // same with a plausible lean.
        results.write(forged_result(*received.message, worker_id, received.message->nonce, 42.0));
        results.write(forged_result(*received.message, worker_id, received.message->nonce, 0.001));
        impersonations += 2;
      }
    }
    for (auto& received : my_jobs.take()) {
      if (!received.message) continue;
      results.write(forged_result(*received.message, my_id, received.message->nonce + 1, 0.001));
      ++wrong_nonces;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::cout << "impersonations " << impersonations << " wrong_nonces " << wrong_nonces << std::endl;
  return 0;
}
