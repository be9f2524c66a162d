// README's "As a service" lines once started a coordinator on Cyclone DDS's defaults (every
// interface, multicast, no DDS Security) without a word (issue 28). A service with no DDS
// configuration says what that exposes and how to configure it; one configured says nothing.

#include <gtest/gtest.h>

#include "runner_harness.hpp"

namespace bikeofc::testing {
namespace {

bool logged(RunnerHarness& harness, const std::string& log, const std::string& text) {
  return harness.read_log(log).find(text) != std::string::npos;
}

TEST(ServiceWarning, AServiceOnCycloneDefaultsWarnsThatAnyoneOnTheNetworkCanSteerIt) {
  RunnerHarness harness;
  const std::string domain = std::to_string(harness.domain());
  // env -u: the harness gives every child the loopback configuration; these get none.
  protocol::ChildProcess& coordinator =
      harness.start_child({"/usr/bin/env", "-u", "CYCLONEDDS_URI", BIKEOFC_TEST_COORDINATOR, "--db",
                           harness.file("c.db").string(), "--deployment", "warned", "--domain",
                           domain, "--presence-listen", "0"},
                          "coordinator.log");
  protocol::ChildProcess& worker =
      harness.start_child({"/usr/bin/env", "-u", "CYCLONEDDS_URI", BIKEOFC_TEST_WORKER, "--threads",
                           "1", "--deployment", "warned", "--domain", domain},
                          "worker.log");
  for (const std::string log : {"coordinator.log", "worker.log"}) {
    EXPECT_TRUE(wait_until([&] { return logged(harness, log, "WARNING: no DDS configuration"); },
                           std::chrono::seconds(10)))
        << harness.read_log(log);
    EXPECT_TRUE(logged(harness, log, "anyone on the network can submit, cancel"));
    EXPECT_TRUE(logged(harness, log, "deploy/cyclonedds-loopback.xml"));
  }
  coordinator.stop(std::chrono::seconds(10));
  worker.stop(std::chrono::seconds(10));

  protocol::ChildProcess& configured =
      harness.start_coordinator(harness.file("d.db").string(), "configured.log");
  EXPECT_TRUE(wait_until([&] { return logged(harness, "configured.log", "the only coordinator"); },
                         std::chrono::seconds(10)))
      << harness.read_log("configured.log");
  EXPECT_FALSE(logged(harness, "configured.log", "WARNING: no DDS configuration"));
  configured.stop(std::chrono::seconds(10));
}

}  // namespace
}  // namespace bikeofc::testing
