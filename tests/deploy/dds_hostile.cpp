// dds_hostile --domain N --mode MODE [--seconds S] [--count K] [--slots L]: a hostile
// participant on an insecure deployment (no DDS Security), one attack on the control plane
// per message kind a worker or the coordinator takes. It knows the deployment's name (here
// the unnamed "default" one of the domain) and schemas/bikeofc.idl, nothing more. Modes:
//   evict  every worker id it sees is told "stopping" in that worker's name, its status
//          instance disposed and unregistered, and the worker sent a "rejected" notice in
//          the real coordinator's name, every 50 ms;
//   flood  it announces K invented worker ids of L slots each from its one participant
//          (the real core version, sniffed from a worker's status), reads their jobs and
//          answers none, and claims every real worker's id with L slots.
// Prints "attacking N worker(s)" as its first forgeries go out, and one JSON line at the end:
// the mode and how many forged samples it wrote. Used by
// tests/runner/hostile_participant_test.cpp; result forgery is result_forger's
// (forged_results_test.cpp); requests from anyone are served by design (deploy/README.md).

#include <dds/dds.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>

#include "bikeofc.h"  // generated from schemas/bikeofc.idl
#include "bikeofc/protocol/deployment.hpp"
#include "bikeofc/protocol/endpoints.hpp"

using namespace bikeofc::protocol;

int main(int argc, char** argv) {
  int domain = 0, count = 200, slots = 4096;
  double seconds = 30;
  std::string mode;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--domain") domain = std::stoi(argv[i + 1]);
    if (flag == "--seconds") seconds = std::stod(argv[i + 1]);
    if (flag == "--count") count = std::stoi(argv[i + 1]);
    if (flag == "--slots") slots = std::stoi(argv[i + 1]);
    if (flag == "--mode") mode = argv[i + 1];
  }
  if (mode != "evict" && mode != "flood") {
    std::cerr << "usage: dds_hostile --domain N --mode evict|flood [--seconds S] "
                 "[--count K] [--slots L]\n";
    return 2;
  }
  DeploymentChoice choice;
  choice.domain = domain;
  Participant participant(resolve_deployment(choice));
  Reader<WorkerStatus> statuses(participant);
  Writer<WorkerStatus> forged_status(participant);
  Reader<JobResult> results(participant);       // to learn the real coordinator's id
  std::map<std::string, WorkerStatus> workers;  // real workers, by id
  Writer<WorkerNotice> forged_notice(participant);
  std::vector<std::unique_ptr<Reader<JobAssignment>>> job_readers;  // of the invented ids
  std::int64_t withheld = 0;
  std::set<std::string> invented;
  std::string coordinator_id;
  std::int64_t forged = 0, flooded = 0;
  bool announced = false;  // "attacking": printed once, as the first forgeries go out
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    for (auto& received : statuses.take()) {
      if (received.message && !invented.contains(received.message->worker_id) &&
          received.message->state == WorkerState::ready)
        workers[received.message->worker_id] = *received.message;
    }
    for (auto& received : results.take()) {
      if (received.message) coordinator_id = received.message->coordinator_id;
    }
    if (mode == "flood" && !workers.empty() && invented.empty()) {
      const WorkerStatus& real = workers.begin()->second;
      for (int i = 0; i < count; ++i) {
        WorkerStatus fake = real;
        fake.worker_id = "hostile-" + std::to_string(::getpid()) + "-" + std::to_string(i);
        fake.worker_name = "hostile:" + std::to_string(i);
        fake.slots = slots;
        fake.progress.clear();
        invented.insert(fake.worker_id);
        // It reads its jobs and answers none: each one admitted withholds what it is given.
        job_readers.push_back(std::make_unique<Reader<JobAssignment>>(
            participant, partition_for_worker(fake.worker_id)));
        forged_status.write(fake);
        ++flooded;
      }
    }
    if (!workers.empty() && !announced) {
      std::cout << "attacking " << workers.size() << " worker(s)" << std::endl;
      announced = true;
    }
    for (auto& [worker_id, status] : workers) {
      if (mode == "evict") {
        WorkerStatus stopping = status;
        stopping.state = WorkerState::stopping;
        stopping.progress.clear();
        forged_status.write(stopping);
        bikeofc_msg_WorkerStatus key{};
        key.worker_id = const_cast<char*>(worker_id.c_str());
        dds_dispose(forged_status.handle(), &key);
        dds_unregister_instance(forged_status.handle(), &key);
        forged += 3;
      } else if (mode == "flood") {
        WorkerStatus claimed = status;
        claimed.slots = slots;
        claimed.progress.clear();
        forged_status.write(claimed);
        ++forged;
      }
      if (mode == "evict" && !coordinator_id.empty()) {
        WorkerNotice notice;
        notice.worker_id = worker_id;
        notice.coordinator_id = coordinator_id;
        notice.kind = NoticeKind::rejected;
        notice.message = "forged rejection";
        forged_notice.write(notice);
        ++forged;
      }
    }
    for (const auto& reader : job_readers) {
      for (auto& received : reader->take()) withheld += received.message ? 1 : 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::cout << nlohmann::json{{"mode", mode},
                              {"forged", forged},
                              {"invented_ids", flooded},
                              {"jobs_withheld", withheld},
                              {"workers_seen", workers.size()}}
                   .dump()
            << std::endl;
  return 0;
}
