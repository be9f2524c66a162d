// `bikeofc compare` compares the trials of two points; on an experiment of a kind that stores
// no trials it says which kind the experiment is (it called every such kind "stability").

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "point_comparison.hpp"
#include "stored_experiment.hpp"
#include "usage_error.hpp"

namespace {

std::string refusal(bikeofc::storage::ResultStore& store, std::int64_t id,
                    const std::string& database) {
  try {
    bikeofc::cli::read_compared_point(store, std::to_string(id) + ":0", database);
  } catch (const bikeofc::cli::UsageError& error) {
    return error.what();
  }
  return "";
}

TEST(CompareKinds, AnExperimentWithoutTrialsIsNamedByItsKind) {
  const StoredExperiment stored;
  bikeofc::storage::ResultStore store(stored.database());
  std::ifstream boundary_file(std::string(BIKEOFC_TEST_SCHEMAS) +
                              "/examples/bikebot/kb-plane-boundary.json");
  const std::int64_t boundary = store.create_experiment(
      bikeofc::spec::parse_experiment(nlohmann::json::parse(boundary_file)), "0.1.0");

  const std::string stability_id = std::to_string(stored.stability_id());
  EXPECT_EQ(refusal(store, stored.stability_id(), stored.database()),
            stability_id + ":0: experiment " + stability_id +
                " is a stability experiment; compare compares trials");
  const std::string boundary_id = std::to_string(boundary);
  EXPECT_EQ(refusal(store, boundary, stored.database()),
            boundary_id + ":0: experiment " + boundary_id +
                " is a boundary experiment; compare compares trials");
  EXPECT_EQ(refusal(store, stored.id(), stored.database()), "") << "a trials experiment compares";
}

}  // namespace
