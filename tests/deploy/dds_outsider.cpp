// dds_outsider --domain N [--tag TAG]: a process that knows only schemas/bikeofc.idl (its
// generated C types and the Cyclone DDS C API, nothing of bikeofc's libraries) and the
// domain id, as an outsider on the host would. It joins the domain with the CYCLONEDDS_URI
// it is given and no discovery tag (with --tag: that tag, as a control that knows it),
// subscribes to every bikeofc topic in every partition (the default one and "*"), and
// watches DDS's built-in topics for other participants, writers and readers. Prints
// "listening" once it is set up and, on SIGTERM, one JSON line: the other participants,
// writers and readers it discovered (with the topic names of the endpoints) and the
// samples it read. Used by outsider_test.cpp.

#include <dds/dds.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "bikeofc.h"  // generated from schemas/bikeofc.idl

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested = true; }

dds_entity_t check(dds_entity_t result, const char* what) {
  if (result < 0) {
    std::cerr << what << " failed: " << dds_strretcode(result) << "\n";
    std::exit(1);
  }
  return result;
}

std::string guid_text(const dds_guid_t& guid) {
  static const char* digits = "0123456789abcdef";
  std::string text;
  for (const unsigned char byte : guid.v) {
    text += digits[byte >> 4];
    text += digits[byte & 15];
  }
  return text;
}

/// Takes every sample of `reader`; counts the valid ones.
std::int64_t take_count(dds_entity_t reader) {
  std::int64_t count = 0;
  void* samples[64] = {};
  dds_sample_info_t infos[64];
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, 64, 64);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) count += infos[i].valid_data ? 1 : 0;
    dds_return_loan(reader, samples, n);
    if (n < 64) break;
  }
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  std::string tag;
  int domain = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--domain")
      domain = std::atoi(argv[i + 1]);
    else if (std::string(argv[i]) == "--tag")
      tag = argv[i + 1];
  }
  if (domain < 0 || argc % 2 == 0) {
    std::cerr << "usage: dds_outsider --domain N [--tag TAG]\n";
    return 2;
  }
  std::signal(SIGTERM, request_stop);
  std::signal(SIGINT, request_stop);
  if (!tag.empty()) {
    const char* uri = std::getenv("CYCLONEDDS_URI");
    std::string config = uri ? std::string(uri) + "," : std::string();
    config += "<CycloneDDS><Domain id=\"any\"><Discovery><Tag>" + tag +
              "</Tag></Discovery></Domain></CycloneDDS>";
    check(dds_create_domain(static_cast<dds_domainid_t>(domain), config.c_str()),
          "dds_create_domain");
  }
  const dds_entity_t participant =
      check(dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr),
            "dds_create_participant");
  dds_guid_t own{};
  dds_get_guid(participant, &own);

  // Every topic of the IDL, in the default partition and in every named one.
  const struct {
    const char* name;
    const dds_topic_descriptor_t* descriptor;
  } topics[] = {{"bikeofc_worker_status", &bikeofc_msg_WorkerStatus_desc},
                {"bikeofc_job", &bikeofc_msg_JobAssignment_desc},
                {"bikeofc_job_result", &bikeofc_msg_JobResult_desc},
                {"bikeofc_request", &bikeofc_msg_Request_desc},
                {"bikeofc_reply", &bikeofc_msg_Reply_desc},
                {"bikeofc_worker_notice", &bikeofc_msg_WorkerNotice_desc},
                {"bikeofc_coordinator", &bikeofc_msg_CoordinatorAnnouncement_desc}};
  dds_qos_t* partitions = dds_create_qos();
  const char* names[] = {"", "*"};
  dds_qset_partition(partitions, 2, names);
  const dds_entity_t subscriber =
      check(dds_create_subscriber(participant, partitions, nullptr), "dds_create_subscriber");
  dds_delete_qos(partitions);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);  // matches volatile writers too
  std::vector<dds_entity_t> readers;
  for (const auto& topic : topics) {
    const dds_entity_t entity =
        check(dds_create_topic(participant, topic.descriptor, topic.name, nullptr, nullptr),
              "dds_create_topic");
    readers.push_back(
        check(dds_create_reader(subscriber, entity, qos, nullptr), "dds_create_reader"));
  }
  dds_delete_qos(qos);
  const dds_entity_t participants_reader =
      check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
            "participants");
  const dds_entity_t publications_reader =
      check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
            "publications");
  const dds_entity_t subscriptions_reader =
      check(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
            "subscriptions");
  std::cout << "listening" << std::endl;

  std::set<std::string> other_participants, other_writers, other_readers, topics_seen;
  std::int64_t samples = 0;
  const auto watch_endpoints = [&](dds_entity_t reader, std::set<std::string>& found) {
    void* buffer[64] = {};
    dds_sample_info_t infos[64];
    const dds_return_t n = dds_read(reader, buffer, infos, 64, 64);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(buffer[i]);
      if (std::memcmp(endpoint->participant_key.v, own.v, sizeof own.v) == 0) continue;
      found.insert(guid_text(endpoint->key));
      topics_seen.insert(endpoint->topic_name ? endpoint->topic_name : "");
    }
    if (n > 0) dds_return_loan(reader, buffer, n);
  };
  while (!stop_requested.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (const dds_entity_t reader : readers) samples += take_count(reader);
    void* buffer[64] = {};
    dds_sample_info_t infos[64];
    const dds_return_t n = dds_read(participants_reader, buffer, infos, 64, 64);
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* found = static_cast<const dds_builtintopic_participant_t*>(buffer[i]);
      if (infos[i].valid_data && std::memcmp(found->key.v, own.v, sizeof own.v) != 0) {
        other_participants.insert(guid_text(found->key));
      }
    }
    if (n > 0) dds_return_loan(participants_reader, buffer, n);
    watch_endpoints(publications_reader, other_writers);
    watch_endpoints(subscriptions_reader, other_readers);
  }
  const nlohmann::json report{{"participants", other_participants.size()},
                              {"writers", other_writers.size()},
                              {"readers", other_readers.size()},
                              {"topics", topics_seen},
                              {"samples", samples}};
  std::cout << report.dump() << std::endl;
  dds_delete(participant);
  return 0;
}
