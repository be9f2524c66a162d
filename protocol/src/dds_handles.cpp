#include "bikeofc/protocol/dds_handles.hpp"

#include <string>

namespace bikeofc::protocol {

dds_return_t check_dds(dds_return_t result, const char* what) {
  if (result < 0) {
    throw DdsError(std::string(what) + " failed: " + dds_strretcode(result));
  }
  return result;
}

Participant::Participant(dds_domainid_t domain)
    : entity_(check_dds(dds_create_participant(domain, nullptr, nullptr),
                        "dds_create_participant (check CYCLONEDDS_URI and the domain id)")) {}

GuardCondition::GuardCondition(const Participant& participant)
    : entity_(check_dds(dds_create_guardcondition(participant.handle()),
                        "dds_create_guardcondition")) {}

WaitSet::WaitSet(const Participant& participant)
    : entity_(check_dds(dds_create_waitset(participant.handle()), "dds_create_waitset")) {}

void WaitSet::attach_reader(dds_entity_t reader) {
  Entity condition(check_dds(dds_create_readcondition(reader, DDS_ANY_STATE),
                             "dds_create_readcondition"));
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
