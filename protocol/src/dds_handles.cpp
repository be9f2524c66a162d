#include "bikeofc/protocol/dds_handles.hpp"

#include <map>
#include <mutex>
#include <string>

namespace bikeofc::protocol {

dds_return_t check_dds(dds_return_t result, const char* what) {
  if (result < 0) {
    throw DdsError(std::string(what) + " failed: " + dds_strretcode(result));
  }
  return result;
}

namespace {

/// The domains this process created, by id, with the configuration each was created with:
/// Cyclone creates a domain id once per process (dds_create_domain refuses a second time),
/// so participants on one id share it, and it goes when the last of them goes.
struct CreatedDomain {
  std::weak_ptr<const Entity> entity;
  std::string config;
};

std::shared_ptr<const Entity> join_domain(const Deployment& deployment) {
  static std::mutex mutex;
  static std::map<dds_domainid_t, CreatedDomain> domains;
  const std::string config = deployment.cyclone_config();
  const std::lock_guard lock(mutex);
  CreatedDomain& created = domains[deployment.domain];
  if (auto shared = created.entity.lock()) {
    if (created.config != config) {
      throw DdsError("DDS domain " + std::to_string(deployment.domain) +
                     " is already in use in this process by another deployment");
    }
    return shared;
  }
  auto entity = std::make_shared<const Entity>(
      check_dds(dds_create_domain(deployment.domain, config.c_str()),
                "dds_create_domain (check CYCLONEDDS_URI and the domain id)"));
  created = {entity, config};
  return entity;
}

}  // namespace

Participant::Participant(const Deployment& deployment)
    : deployment_(deployment),
      domain_(join_domain(deployment)),
      entity_(check_dds(dds_create_participant(deployment.domain, nullptr, nullptr),
                        "dds_create_participant (check CYCLONEDDS_URI and the domain id)")) {}

GuardCondition::GuardCondition(const Participant& participant)
    : entity_(check_dds(dds_create_guardcondition(participant.handle()),
                        "dds_create_guardcondition")) {}

WaitSet::WaitSet(const Participant& participant)
    : entity_(check_dds(dds_create_waitset(participant.handle()), "dds_create_waitset")) {}

void WaitSet::attach_reader(dds_entity_t reader) {
  Entity condition(
      check_dds(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition"));
  check_dds(dds_waitset_attach(entity_.handle(), condition.handle(), 0), "dds_waitset_attach");
  conditions_.push_back(std::move(condition));
}

void WaitSet::attach(const GuardCondition& guard) {
  check_dds(dds_waitset_attach(entity_.handle(), guard.handle(), 0), "dds_waitset_attach");
}

int WaitSet::wait(dds_duration_t timeout) {
  return check_dds(dds_waitset_wait(entity_.handle(), nullptr, 0, timeout), "dds_waitset_wait");
}

}  // namespace bikeofc::protocol
