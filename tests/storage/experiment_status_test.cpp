// ExperimentStatus: every status survives its text, and which ones are finished or resumable.

#include "bikeofc/storage/experiment_status.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace bikeofc::storage {
namespace {

constexpr ExperimentStatus kAll[] = {ExperimentStatus::accepting, ExperimentStatus::queued,
                                     ExperimentStatus::running,   ExperimentStatus::done,
                                     ExperimentStatus::failed,    ExperimentStatus::cancelled};

TEST(ExperimentStatus, EveryStatusReadsBackFromItsText) {
  for (const ExperimentStatus status : kAll) {
    EXPECT_EQ(experiment_status_from_string(to_string(status)), status) << to_string(status);
  }
}

TEST(ExperimentStatus, UnknownTextIsRefusedNamingItAndTheAllowedValues) {
  try {
    experiment_status_from_string("paused");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("\"paused\""), std::string::npos) << message;
    EXPECT_NE(message.find("accepting, queued, running, done, failed, cancelled"),
              std::string::npos)
        << message;
  }
}

TEST(ExperimentStatus, DoneFailedAndCancelledAreFinished) {
  EXPECT_FALSE(is_finished(ExperimentStatus::accepting));
  EXPECT_FALSE(is_finished(ExperimentStatus::queued));
  EXPECT_FALSE(is_finished(ExperimentStatus::running));
  EXPECT_TRUE(is_finished(ExperimentStatus::done));
  EXPECT_TRUE(is_finished(ExperimentStatus::failed));
  EXPECT_TRUE(is_finished(ExperimentStatus::cancelled));
}

TEST(ExperimentStatus, QueuedRunningAndFailedAreResumableButNeverAccepting) {
  EXPECT_FALSE(is_resumable(ExperimentStatus::accepting));
  EXPECT_TRUE(is_resumable(ExperimentStatus::queued));
  EXPECT_TRUE(is_resumable(ExperimentStatus::running));
  EXPECT_FALSE(is_resumable(ExperimentStatus::done));
  EXPECT_TRUE(is_resumable(ExperimentStatus::failed));
  EXPECT_FALSE(is_resumable(ExperimentStatus::cancelled));
}

}  // namespace
}  // namespace bikeofc::storage
