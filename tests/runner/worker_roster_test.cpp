// WorkerRoster (coordinator/worker_roster.hpp) without DDS: what a hostile participant's
// WorkerStatus samples can and cannot change about the coordinator's workers.

#include "bikeofc/coordinator/worker_roster.hpp"

#include <gtest/gtest.h>

namespace bikeofc::coordinator {
namespace {

constexpr std::uint64_t honest = 11, hostile = 99;

TEST(WorkerRoster, AForgedStoppingOfAnotherParticipantsWorkerIsRefused) {
  WorkerRoster roster({});
  EXPECT_EQ(roster.on_status("w1", honest, false), StatusDecision::join);
  EXPECT_EQ(roster.on_status("w1", hostile, true), StatusDecision::foreign);
  EXPECT_EQ(roster.on_status("w1", hostile, false), StatusDecision::foreign);
  EXPECT_TRUE(roster.contains("w1"));
  EXPECT_EQ(roster.on_status("w1", honest, false), StatusDecision::update);
  EXPECT_EQ(roster.on_status("w1", honest, true), StatusDecision::leave);
}

TEST(WorkerRoster, ByDefaultAParticipantHoldsOneWorkerId) {
  WorkerRoster roster({});
  EXPECT_EQ(roster.on_status("w1", honest, false), StatusDecision::join);
  EXPECT_EQ(roster.on_status("w2", honest, false), StatusDecision::too_many_ids);
}

TEST(WorkerRoster, AStoppingOfAnUnknownIdAdmitsNothing) {
  WorkerRoster roster({});
  EXPECT_EQ(roster.on_status("w1", hostile, true), StatusDecision::leave);
  EXPECT_FALSE(roster.contains("w1"));
  EXPECT_EQ(roster.on_status("w1", 0, false), StatusDecision::unknown_sender);
  EXPECT_FALSE(roster.contains("w1"));
}

TEST(WorkerRoster, OneParticipantHoldsAtMostItsCapOfIds) {
  WorkerRoster roster({.max_ids_per_participant = 3, .max_slots_per_worker = 8});
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(roster.on_status("fake" + std::to_string(i), hostile, false), StatusDecision::join);
  for (int i = 3; i < 100; ++i)
    EXPECT_EQ(roster.on_status("fake" + std::to_string(i), hostile, false),
              StatusDecision::too_many_ids);
  // Another participant is not affected by the flood.
  EXPECT_EQ(roster.on_status("w1", honest, false), StatusDecision::join);
  // An id given back frees a place.
  roster.remove("fake0");
  EXPECT_EQ(roster.on_status("fake3", hostile, false), StatusDecision::join);
  EXPECT_EQ(roster.usable_slots(4096), 8);
  EXPECT_EQ(roster.usable_slots(5), 5);
  EXPECT_EQ(roster.usable_slots(-1), 0);
}

TEST(WorkerRoster, WorkersWhoseParticipantHasNoStatusWriterHaveDeparted) {
  WorkerRoster roster({.max_ids_per_participant = 2, .max_slots_per_worker = 8});
  roster.on_status("a", 1, false);
  roster.on_status("b", 2, false);
  roster.on_status("c", 2, false);
  EXPECT_EQ(roster.departed({1, 2}), std::vector<std::string>{});
  EXPECT_EQ(roster.departed({1}), (std::vector<std::string>{"b", "c"}));
  EXPECT_EQ(roster.departed({}), (std::vector<std::string>{"a", "b", "c"}));
}

}  // namespace
}  // namespace bikeofc::coordinator
