// A boundary experiment in the store (schemas/results.sql, version 10): its row and lattice
// points as any experiment's, its stored analyses read back by point for the coordinator's
// trace, and its boundaries table rows written, replaced and read back whole, bit for bit.

#include <gtest/gtest.h>

#include "bikeofc/storage/result_store.hpp"
#include "storage_test_support.hpp"

namespace bikeofc::storage {
namespace {

TEST(BoundaryRows, ABoundaryExperimentIsStoredWithEveryLatticePoint) {
  testing_support::TemporaryDirectory directory;
  ResultStore store((directory.path() / "b.db").string());
  const std::int64_t id = store.create_experiment(testing_support::boundary_plane_spec(), "0.1.0");
  const auto row = store.experiment(id);
  ASSERT_TRUE(row);
  EXPECT_TRUE(std::holds_alternative<spec::BoundaryComputation>(row->computation));
  EXPECT_EQ(row->computation, testing_support::boundary_plane_spec().computation);
  EXPECT_EQ(row->results_total, 2 * 5 * 5);
  EXPECT_EQ(store.point_stabilities(id).size(), 2u * 5u * 5u);
  EXPECT_TRUE(store.stored_analyses(id).empty());
}

TEST(BoundaryRows, StoredAnalysesComeBackByPointBitForBit) {
  testing_support::TemporaryDirectory directory;
  ResultStore store((directory.path() / "b.db").string());
  const std::int64_t id = store.create_experiment(testing_support::boundary_plane_spec(), "0.1.0");
  std::vector<StoredStability> rows(2);
  for (int k = 0; k < 2; ++k) {
    rows[k].experiment_id = id;
    rows[k].point = k == 0 ? 31 : 4;
    rows[k].stability.sampled.spectral_radius = 1.0 + 1.0 / 3.0 * k;
    rows[k].stability.sampled.control_interval = 0.01;
    rows[k].stability.sampled.dimension = 8;
    if (k == 1)
      rows[k].stability.continuous = core::ContinuousStability{-0.1 / 3.0, 2.5, true, 1e-13};
    rows[k].core_version = "0.1.0";
  }
  ASSERT_EQ(store.insert_stability(rows), 2);
  const auto analyses = store.stored_analyses(id);
  ASSERT_EQ(analyses.size(), 2u);
  EXPECT_EQ(analyses[0].first, 4);
  EXPECT_EQ(analyses[1].first, 31);
  EXPECT_EQ(analyses[0].second.sampled.spectral_radius, 1.0 + 1.0 / 3.0);
  ASSERT_TRUE(analyses[0].second.continuous);
  EXPECT_EQ(analyses[0].second.continuous->spectral_abscissa, -0.1 / 3.0);
  EXPECT_FALSE(analyses[1].second.continuous);
}

TEST(BoundaryRows, BoundariesAreReplacedAndReadBackWhole) {
  testing_support::TemporaryDirectory directory;
  ResultStore store((directory.path() / "b.db").string());
  const std::int64_t id = store.create_experiment(testing_support::boundary_plane_spec(), "0.1.0");
  std::vector<StoredBoundary> rows(2);
  for (int k = 0; k < 2; ++k) {
    rows[k].experiment_id = id;
    rows[k].grid_point = 1 - k;
    rows[k].values = {{"tau3", k == 0 ? 0.3 : 0.2}};
    rows[k].status = "tracing";
    rows[k].level = 1;
    rows[k].evaluations = 9;
    rows[k].lattice_points = 5;
    rows[k].stable_fraction = 1.0 / 3.0;
  }
  store.store_boundaries(rows);
  rows[0].status = "done";
  rows[0].level = 2;
  rows[0].polylines = {{{0.1 + 0.2, 1.0 / 3.0}, {7.5, 2.5}, {0.1 + 0.2, 1.0 / 3.0}},
                       {{0.0, 1e-300}, {30.0, 10.0}}};
  store.store_boundaries(std::span(rows).first(1));
  const auto read = store.boundaries(id);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0], rows[1]) << "by grid point";
  EXPECT_EQ(read[1], rows[0]) << "replaced, the polylines bit for bit";
}

}  // namespace
}  // namespace bikeofc::storage
