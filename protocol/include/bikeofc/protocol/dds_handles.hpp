#pragma once
// Small RAII owners of Cyclone DDS C API entities (there is no C++ binding in Debian).
// Deleting a participant deletes everything it owns; the owners below delete their own
// entity only, and must not outlive their participant.

#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bikeofc/protocol/deployment.hpp"

namespace bikeofc::protocol {

/// A DDS call failed (the message names the call and Cyclone's return code).
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Returns `result` if it is a valid entity handle or DDS_RETCODE_OK.
/// @throws DdsError naming `what` otherwise.
dds_return_t check_dds(dds_return_t result, const char* what);

/// Owns one entity handle; dds_delete on destruction.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t handle() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }
  void reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

/// Owns a dds_qos_t.
class Qos {
 public:
  Qos() : qos_(dds_create_qos()) {}
  ~Qos() { dds_delete_qos(qos_); }
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return qos_; }

  Qos& reliable(dds_duration_t max_blocking_time = DDS_SECS(1)) {
    dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, max_blocking_time);
    return *this;
  }
  Qos& transient_local() {
    dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
    return *this;
  }
  Qos& volatile_durability() {
    dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
    return *this;
  }
  Qos& keep_last(int32_t depth) {
    dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
    return *this;
  }
  Qos& keep_all() {
    dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
    return *this;
  }
  Qos& partition(const std::string& name) {
    dds_qset_partition1(qos_, name.c_str());
    return *this;
  }

 private:
  dds_qos_t* qos_;
};

/// A domain participant of one deployment. Its domain is created with the deployment's
/// Cyclone configuration and discovery tag (Deployment::cyclone_config), so that it
/// discovers only participants of the same deployment; its endpoints are in the
/// deployment's partitions (endpoints.hpp). The lease (how soon others notice this process
/// is gone) comes from the configuration (deploy/cyclonedds-loopback.xml: 1 s).
/// Participants of one process on one domain id share the domain, and must then be of the
/// same deployment.
class Participant {
 public:
  /// @throws DdsError if the domain cannot be joined (e.g. a bad CYCLONEDDS_URI, or this
  /// process already has the domain id with another deployment).
  explicit Participant(const Deployment& deployment);
  dds_entity_t handle() const { return entity_.handle(); }
  const Deployment& deployment() const { return deployment_; }

 private:
  Deployment deployment_;
  std::shared_ptr<const Entity> domain_;  // deleted after the participant (declared before it)
  Entity entity_;
};

/// A guard condition, to wake a waitset from another thread or a signal handler's flag.
class GuardCondition {
 public:
  explicit GuardCondition(const Participant& participant);
  void trigger() const { dds_set_guardcondition(entity_.handle(), true); }
  void clear() const { dds_set_guardcondition(entity_.handle(), false); }
  dds_entity_t handle() const { return entity_.handle(); }

 private:
  Entity entity_;
};

/// A waitset over readers' data and guard conditions.
class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);
  /// Wakes when the reader has any sample, valid or not (instance state changes included).
  void attach_reader(dds_entity_t reader);
  void attach(const GuardCondition& guard);
  /// Blocks until something triggers or `timeout` passes; returns the number triggered.
  int wait(dds_duration_t timeout);

 private:
  Entity entity_;
  std::vector<Entity> conditions_;
};

}  // namespace bikeofc::protocol
