// dds_eavesdropper --domain N: a participant that tries to read a deployment's traffic.
// It joins the domain as a member of the deployment named in its environment
// (BIKEOFC_DEPLOYMENT: the deployment's discovery tag and partitions), with whatever
// CYCLONEDDS_URI it is given (no certificate, another CA's, or a valid one as the
// control), and subscribes to the topics that carry work and
// results: worker status, jobs (every worker's partition), job results and replies.
// Prints "listening" once its readers exist, "<topic> writers matched: N" whenever that
// changes, and on SIGTERM one JSON line: per topic the samples read ("denied" where DDS
// Security refused the reader) and, as "<topic>_writers", the most writers it matched.
// Used by security_test.cpp.

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "bikeofc/protocol/endpoints.hpp"

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested = true; }

/// One topic's reader, or the reason there is none.
template <class Message>
struct Tap {
  std::string topic;
  std::unique_ptr<bikeofc::protocol::Reader<Message>> reader;
  std::int64_t samples = 0;
  std::int32_t matched = 0;       // remote writers matched now
  std::int32_t most_matched = 0;  // and at most

  Tap(const bikeofc::protocol::Participant& participant, std::string name,
      const std::string& partition)
      : topic(std::move(name)) {
    try {
      reader = std::make_unique<bikeofc::protocol::Reader<Message>>(participant, partition);
    } catch (const bikeofc::protocol::DdsError&) {
      // DDS Security refused the reader (or its topic): reported as "denied".
    }
  }
  void poll() {
    if (!reader) return;
    for (const auto& received : reader->take()) {
      if (received.message || !received.malformed.empty()) ++samples;
    }
    // Printed when it changes, so that a test can wait until a writer is matched.
    if (const std::int32_t now = reader->matched_writers(); now != matched) {
      matched = now;
      most_matched = std::max(most_matched, now);
      std::cout << topic << " writers matched: " << now << std::endl;
    }
  }
  void report(nlohmann::json& out) const {
    out[topic] = reader ? nlohmann::json(samples) : nlohmann::json("denied");
    if (reader) out[topic + "_writers"] = most_matched;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) != "--domain") {
    std::cerr << "usage: dds_eavesdropper --domain N\n";
    return 2;
  }
  std::signal(SIGTERM, request_stop);
  std::signal(SIGINT, request_stop);
  try {
    bikeofc::protocol::DeploymentChoice choice;
    choice.domain = std::atoi(argv[2]);
    const bikeofc::protocol::Participant participant(bikeofc::protocol::resolve_deployment(choice));
    Tap<bikeofc::protocol::WorkerStatus> status(participant, "worker_status", "");
    // A wildcard partition matches every worker's job partition.
    Tap<bikeofc::protocol::JobAssignment> jobs(participant, "job",
                                               bikeofc::protocol::partition_for_worker("*"));
    Tap<bikeofc::protocol::JobResult> results(participant, "job_result", "");
    Tap<bikeofc::protocol::Reply> replies(participant, "reply", "");
    std::cout << "listening" << std::endl;
    while (!stop_requested.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      status.poll();
      jobs.poll();
      results.poll();
      replies.poll();
    }
    nlohmann::json report;
    status.report(report);
    jobs.report(report);
    results.report(report);
    replies.report(report);
    std::cout << report.dump() << std::endl;
  } catch (const std::exception& error) {
    // Without any permission the participant itself may be refused: nothing was read.
    std::cout << nlohmann::json{{"participant", "denied"}, {"error", error.what()}}.dump()
              << std::endl;
    return 0;
  }
  return 0;
}
