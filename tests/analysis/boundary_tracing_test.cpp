// Boundary tracing (analysis/boundary_tracing.hpp) on rates whose stable regions are known
// exactly: the traced classification of every point of the full lattice, the boundary's
// distance from the true curve, the evaluations against the grid, determinism, and the
// documented blind spot.

#include "bikeofc/analysis/boundary_tracing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

namespace bikeofc::analysis {
namespace {

// Stable inside the ellipse centred at (0.4, 0.55) with semi-axes 0.3 and 0.2: r - 1 < 0.
double ellipse_radius(double x, double y) {
  return std::sqrt((x - 0.4) * (x - 0.4) / 0.09 + (y - 0.55) * (y - 0.55) / 0.04);
}
double ellipse_rate(double x, double y) { return ellipse_radius(x, y) - 1.0; }

TEST(BoundaryTracing, ClassifiesEveryGridPointAsTheFullGridWithATenthOfItsEvaluations) {
  const BoundaryTracingSettings settings{.coarse_points = 11, .levels = 4};
  const TracedBoundary traced = trace_boundary(ellipse_rate, {0, 1}, {0, 1}, settings);
  ASSERT_EQ(traced.lattice_points, 161);
  const int n = traced.lattice_points;
  int wrong = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const bool truth =
          ellipse_rate(lattice_coordinate({0, 1}, i, n), lattice_coordinate({0, 1}, j, n)) < 0;
      wrong += traced.lattice_stable[static_cast<std::size_t>(i) * n + j] != truth;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_LE(traced.samples.size() * 10, static_cast<std::size_t>(n) * n)
      << traced.samples.size() << " evaluations against a grid of " << n * n;
}

TEST(BoundaryTracing, TheBoundaryIsOneClosedCurveWithinALatticeSpacingOfTheTrueOne) {
  const TracedBoundary traced = trace_boundary(ellipse_rate, {0, 1}, {0, 1}, {11, 4});
  ASSERT_EQ(traced.polylines.size(), 1u);
  const auto& line = traced.polylines.front();
  ASSERT_GT(line.size(), 100u);
  EXPECT_EQ(line.front(), line.back()) << "closed";
  const double spacing = 1.0 / (traced.lattice_points - 1);
  for (const auto& [x, y] : line) {
    // Within one spacing of the curve: the radius within spacing / (smallest semi-axis).
    EXPECT_LT(std::abs(ellipse_radius(x, y) - 1.0), spacing / 0.2) << x << ", " << y;
  }
}

TEST(BoundaryTracing, ARegionCutByTheRectangleGivesAnOpenCurveEndingOnItsEdge) {
  // Stable below the line y = 0.3 + 0.2 x.
  const TracedBoundary traced =
      trace_boundary([](double x, double y) { return y - 0.3 - 0.2 * x; }, {0, 1}, {0, 1}, {6, 3});
  ASSERT_EQ(traced.polylines.size(), 1u);
  const auto& line = traced.polylines.front();
  EXPECT_NE(line.front(), line.back());
  for (const auto& end : {line.front(), line.back()}) {
    EXPECT_TRUE(std::abs(end[0]) < 1e-12 || std::abs(end[0] - 1) < 1e-12) << end[0];
  }
  for (const auto& [x, y] : line) EXPECT_NEAR(y, 0.3 + 0.2 * x, 1e-12);  // linear: exact
}

TEST(BoundaryTracing, EvaluatesTheSamePointsInTheSameOrderEveryTime) {
  std::vector<std::pair<double, double>> first, second;
  trace_boundary(
      [&](double x, double y) {
        first.emplace_back(x, y);
        return ellipse_rate(x, y);
      },
      {0, 1}, {0, 1}, {11, 3});
  trace_boundary(
      [&](double x, double y) {
        second.emplace_back(x, y);
        return ellipse_rate(x, y);
      },
      {0, 1}, {0, 1}, {11, 3});
  EXPECT_EQ(first, second);
  std::set<std::pair<double, double>> distinct(first.begin(), first.end());
  EXPECT_EQ(distinct.size(), first.size()) << "each point evaluated once";
}

TEST(BoundaryTracing, ReplayingLevelByLevelFromKnownRatesTracesWhatTheEvaluatorTraces) {
  // As the coordinator runs it: each level's missing points evaluated in reverse order (as
  // workers might return them), the trace replayed from the known rates after each level.
  const BoundaryTracingSettings settings{.coarse_points = 11, .levels = 3};
  const TracedBoundary direct = trace_boundary(ellipse_rate, {0, 1}, {0, 1}, settings);
  std::map<LatticePoint, double> rates;
  const auto known = [&rates](LatticePoint p) -> std::optional<double> {
    if (const auto found = rates.find(p); found != rates.end()) return found->second;
    return std::nullopt;
  };
  const int n = boundary_lattice_points(settings);
  int rounds = 0;
  BoundaryTraceProgress progress = replay_boundary_trace(known, {0, 1}, {0, 1}, settings);
  while (!progress.complete()) {
    EXPECT_EQ(progress.level, rounds);
    EXPECT_TRUE(std::is_sorted(progress.missing.begin(), progress.missing.end()));
    for (auto p = progress.missing.rbegin(); p != progress.missing.rend(); ++p) {
      rates[*p] =
          ellipse_rate(lattice_coordinate({0, 1}, p->i, n), lattice_coordinate({0, 1}, p->j, n));
    }
    ++rounds;
    progress = replay_boundary_trace(known, {0, 1}, {0, 1}, settings);
  }
  EXPECT_EQ(rounds, settings.levels + 1) << "the coarse grid and one round per level";
  EXPECT_EQ(progress.traced.polylines, direct.polylines);
  EXPECT_EQ(progress.traced.lattice_stable, direct.lattice_stable);
  ASSERT_EQ(progress.traced.samples.size(), direct.samples.size());
  for (std::size_t k = 0; k < direct.samples.size(); ++k) {
    EXPECT_EQ(progress.traced.samples[k].x, direct.samples[k].x);
    EXPECT_EQ(progress.traced.samples[k].y, direct.samples[k].y);
  }
  // A rate known beyond what a level wants changes nothing: the trace asks only for its own.
  rates[{1, 1}] = -1.0;
  EXPECT_EQ(replay_boundary_trace(known, {0, 1}, {0, 1}, settings).traced.polylines,
            direct.polylines);
}

TEST(BoundaryTracing, MissesARegionInsideOneCoarseCellAsDocumented) {
  // A disk of radius 0.02 at the centre of the coarse cell [0, 0.1]^2: no coarse corner is
  // stable, so nothing is refined there.
  const auto disk = [](double x, double y) { return std::hypot(x - 0.05, y - 0.05) - 0.02; };
  EXPECT_TRUE(trace_boundary(disk, {0, 1}, {0, 1}, {11, 4}).polylines.empty());
  // With a coarse grid fine enough to touch it, it is found.
  EXPECT_EQ(trace_boundary(disk, {0, 1}, {0, 1}, {41, 2}).polylines.size(), 1u);
}

TEST(BoundaryTracing, RefusesSettingsOutOfRange) {
  EXPECT_THROW(trace_boundary(ellipse_rate, {0, 1}, {0, 1}, {1, 3}), std::invalid_argument);
  EXPECT_THROW(trace_boundary(ellipse_rate, {0, 1}, {0, 1}, {11, -1}), std::invalid_argument);
  EXPECT_THROW(trace_boundary(ellipse_rate, {1, 1}, {0, 1}, {11, 3}), std::invalid_argument);
  EXPECT_THROW(trace_boundary(ellipse_rate, {0, 1}, {0, 1}, {101, 5}), std::invalid_argument);
}

}  // namespace
}  // namespace bikeofc::analysis
