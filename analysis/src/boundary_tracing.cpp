#include "bikeofc/analysis/boundary_tracing.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace bikeofc::analysis {
namespace {

using Cell = std::pair<int, int>;  // lattice coordinates of a cell's lower-left corner

class Tracer {
 public:
  Tracer(const std::function<std::optional<double>(LatticePoint)>& known, PlaneRange x,
         PlaneRange y, int n)
      : known_(known), x_(x), y_(y), n_(n), index_(static_cast<std::size_t>(n) * n, -1) {}

  int n() const { return n_; }
  std::vector<PlaneSample>& samples() { return samples_; }

  bool sampled(int i, int j) const { return index_[flat(i, j)] >= 0; }
  const PlaneSample& sample(int i, int j) const { return samples_[index_[flat(i, j)]]; }

  // Takes the known rates of the points not yet sampled, in lattice order (i slowest),
  // whatever order the caller found them in; returns the points whose rate is not known.
  std::vector<LatticePoint> evaluate(const std::set<Cell>& points) {
    std::vector<LatticePoint> missing;
    for (const auto& [i, j] : points) {
      if (sampled(i, j)) continue;
      const std::optional<double> rate = known_({i, j});
      if (!rate) {
        missing.push_back({i, j});
        continue;
      }
      PlaneSample s;
      s.x = coordinate(x_, i);
      s.y = coordinate(y_, j);
      s.rate = *rate;
      s.stable = s.rate < 0.0;  // NaN: not stable
      index_[flat(i, j)] = static_cast<int>(samples_.size());
      samples_.push_back(s);
    }
    return missing;
  }

  bool mixed(const Cell& cell, int size) const {
    const auto [i, j] = cell;
    const bool first = sample(i, j).stable;
    return sample(i + size, j).stable != first || sample(i + size, j + size).stable != first ||
           sample(i, j + size).stable != first;
  }

 private:
  std::size_t flat(int i, int j) const { return static_cast<std::size_t>(i) * n_ + j; }
  double coordinate(PlaneRange range, int i) const { return lattice_coordinate(range, i, n_); }

  const std::function<std::optional<double>(LatticePoint)>& known_;
  PlaneRange x_, y_;
  int n_;
  std::vector<int> index_;
  std::vector<PlaneSample> samples_;
};

void add_corners(const Cell& cell, int size, std::set<Cell>& points) {
  const auto [i, j] = cell;
  points.insert({i, j});
  points.insert({i + size, j});
  points.insert({i, j + size});
  points.insert({i + size, j + size});
}

// Where the boundary crosses the edge from lattice point a to b (their stability differs):
// linear in the rates where both are finite, else the midpoint.
std::array<double, 2> crossing(const PlaneSample& a, const PlaneSample& b) {
  double t = 0.5;
  if (std::isfinite(a.rate) && std::isfinite(b.rate) && a.rate != b.rate)
    t = std::clamp(a.rate / (a.rate - b.rate), 0.0, 1.0);
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

// Marching squares on the finest mixed cells, chained into polylines by shared edges.
std::vector<std::vector<std::array<double, 2>>> polylines(const Tracer& tracer,
                                                          const std::set<Cell>& cells) {
  const long n = tracer.n();
  // Edge keys: 2 * (i * n + j) + 0 for (i, j)-(i+1, j), + 1 for (i, j)-(i, j+1).
  std::map<long, std::array<double, 2>> points;
  std::map<long, std::vector<long>> neighbours;
  auto edge_point = [&](long key) {
    if (auto found = points.find(key); found != points.end()) return;
    const long base = key / 2;
    const int i = static_cast<int>(base / n), j = static_cast<int>(base % n);
    points[key] = key % 2 == 0 ? crossing(tracer.sample(i, j), tracer.sample(i + 1, j))
                               : crossing(tracer.sample(i, j), tracer.sample(i, j + 1));
  };
  auto connect = [&](long a, long b) {
    edge_point(a);
    edge_point(b);
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  };
  for (const auto& [i, j] : cells) {
    const bool c0 = tracer.sample(i, j).stable, c1 = tracer.sample(i + 1, j).stable;
    const bool c2 = tracer.sample(i + 1, j + 1).stable, c3 = tracer.sample(i, j + 1).stable;
    const long e0 = 2 * (i * n + j), e1 = 2 * ((i + 1) * n + j) + 1;
    const long e2 = 2 * (i * n + j + 1), e3 = 2 * (i * n + j) + 1;
    std::vector<long> crossed;
    if (c0 != c1) crossed.push_back(e0);
    if (c1 != c2) crossed.push_back(e1);
    if (c2 != c3) crossed.push_back(e2);
    if (c3 != c0) crossed.push_back(e3);
    if (crossed.size() == 2) {
      connect(crossed[0], crossed[1]);
    } else if (crossed.size() == 4) {
      // A saddle: the mean of the corners decides whether the diagonal of c0 and c2 is
      // connected through the centre (then c1 and c3 are cut off) or not.
      const double centre = (tracer.sample(i, j).rate + tracer.sample(i + 1, j).rate +
                             tracer.sample(i + 1, j + 1).rate + tracer.sample(i, j + 1).rate) /
                            4.0;
      if ((centre < 0.0) == c0) {
        connect(e0, e1);
        connect(e2, e3);
      } else {
        connect(e3, e0);
        connect(e1, e2);
      }
    }
  }
  // Chains: from the ends of open ones (one neighbour) first, then the closed ones.
  std::vector<std::vector<std::array<double, 2>>> lines;
  std::set<long> used;
  auto walk = [&](long start) {
    std::vector<std::array<double, 2>> line{points[start]};
    used.insert(start);
    long previous = -1, current = start;
    for (;;) {
      long next = -1;
      for (long candidate : neighbours[current]) {
        if (candidate != previous && (!used.count(candidate) || candidate == start)) {
          next = candidate;
          break;
        }
      }
      if (next < 0) break;
      line.push_back(points[next]);
      if (next == start) break;  // closed
      used.insert(next);
      previous = current;
      current = next;
    }
    lines.push_back(std::move(line));
  };
  for (const auto& [key, adjacent] : neighbours)
    if (adjacent.size() == 1 && !used.count(key)) walk(key);
  for (const auto& [key, adjacent] : neighbours)
    if (!used.count(key)) walk(key);
  return lines;
}

}  // namespace

double lattice_coordinate(PlaneRange range, int k, int points) {
  // As spec::linspace_value computes a sweep's values, bit for bit: a boundary experiment's
  // lattice points are its sweep points.
  if (k == points - 1) return range.high;  // exactly, as a grid's last point
  const double step = (range.high - range.low) / static_cast<double>(points - 1);
  return range.low + static_cast<double>(k) * step;
}

int boundary_lattice_points(const BoundaryTracingSettings& settings) {
  if (settings.coarse_points < 2 || settings.levels < 0 || settings.levels > 16)
    throw std::invalid_argument(
        "boundary tracing: coarse_points must be >= 2 and levels in [0, 16]");
  const long lattice = static_cast<long>(settings.coarse_points - 1) * (1L << settings.levels) + 1;
  if (lattice > kMaxBoundaryLatticePoints)
    throw std::invalid_argument(
        "boundary tracing: (coarse_points - 1) * 2^levels + 1 = " + std::to_string(lattice) +
        " lattice points per axis; at most " + std::to_string(kMaxBoundaryLatticePoints));
  return static_cast<int>(lattice);
}

BoundaryTraceProgress replay_boundary_trace(
    const std::function<std::optional<double>(LatticePoint)>& known, PlaneRange x, PlaneRange y,
    const BoundaryTracingSettings& settings) {
  const int n = boundary_lattice_points(settings);
  if (!(x.high > x.low) || !(y.high > y.low))
    throw std::invalid_argument("boundary tracing: each range needs high > low");
  Tracer tracer(known, x, y, n);
  BoundaryTraceProgress progress;
  progress.traced.lattice_points = n;
  const auto stop = [&](int level, std::vector<LatticePoint> missing) {
    progress.level = level;
    progress.missing = std::move(missing);
    progress.traced.samples = std::move(tracer.samples());
    return std::move(progress);
  };

  // Level 0: the coarse grid.
  int size = 1 << settings.levels;
  std::set<Cell> active;
  for (int i = 0; i + size < n; i += size)
    for (int j = 0; j + size < n; j += size) active.insert({i, j});
  {
    std::set<Cell> corners;
    for (const Cell& cell : active) add_corners(cell, size, corners);
    if (auto missing = tracer.evaluate(corners); !missing.empty()) return stop(0, missing);
  }
  // Each level: the mixed cells and the cells beside them, split in four.
  std::vector<std::set<Cell>> refined_at_level;  // cell origins, per level, of that level's size
  for (int level = 0; level < settings.levels; ++level) {
    std::set<Cell> refine;
    for (const Cell& cell : active) {
      if (!tracer.mixed(cell, size)) continue;
      // The cell and the four that share an edge with it: a boundary that dips into a
      // neighbour through the shared edge and leaves by it again shows only there.
      for (const auto& [di, dj] : {std::pair{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
        const int i = cell.first + di * size, j = cell.second + dj * size;
        if (i >= 0 && j >= 0 && i + size < n && j + size < n) refine.insert({i, j});
      }
    }
    const int half = size / 2;
    std::set<Cell> children, points;
    for (const auto& [i, j] : refine) {
      for (const Cell& child :
           {Cell{i, j}, Cell{i + half, j}, Cell{i, j + half}, Cell{i + half, j + half}}) {
        children.insert(child);
        add_corners(child, half, points);
      }
    }
    if (auto missing = tracer.evaluate(points); !missing.empty()) return stop(level + 1, missing);
    refined_at_level.push_back(std::move(refine));
    active = std::move(children);
    size = half;
  }
  std::set<Cell> finest_mixed;
  for (const Cell& cell : active)
    if (tracer.mixed(cell, size)) finest_mixed.insert(cell);

  TracedBoundary& traced = progress.traced;
  progress.level = settings.levels + 1;
  traced.polylines = polylines(tracer, finest_mixed);
  // The lattice's stability by the trace: every coarse cell filled with its corner's sign,
  // then level by level every refined cell's children with theirs (a cell is refined when
  // its corners disagree, so an unrefined cell's corners agree), then every sample's own.
  traced.lattice_stable.assign(static_cast<std::size_t>(n) * n, false);
  auto fill = [&](const Cell& cell, int cell_size) {
    const bool stable = tracer.sample(cell.first, cell.second).stable;
    for (int i = cell.first; i <= cell.first + cell_size; ++i)
      for (int j = cell.second; j <= cell.second + cell_size; ++j)
        traced.lattice_stable[static_cast<std::size_t>(i) * n + j] = stable;
  };
  int cell_size = 1 << settings.levels;
  for (int i = 0; i + cell_size < n; i += cell_size)
    for (int j = 0; j + cell_size < n; j += cell_size) fill({i, j}, cell_size);
  for (const std::set<Cell>& refined : refined_at_level) {
    const int half = cell_size / 2;
    for (const auto& [i, j] : refined)
      for (const Cell& child :
           {Cell{i, j}, Cell{i + half, j}, Cell{i, j + half}, Cell{i + half, j + half}})
        fill(child, half);
    cell_size = half;
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (tracer.sampled(i, j))
        traced.lattice_stable[static_cast<std::size_t>(i) * n + j] = tracer.sample(i, j).stable;
  traced.samples = std::move(tracer.samples());
  return progress;
}

TracedBoundary trace_boundary(const std::function<double(double x, double y)>& rate, PlaneRange x,
                              PlaneRange y, const BoundaryTracingSettings& settings) {
  // Level by level: replay on the rates so far, evaluate what the level wants, again.
  std::map<LatticePoint, double> rates;
  const auto known = [&rates](LatticePoint p) -> std::optional<double> {
    if (const auto found = rates.find(p); found != rates.end()) return found->second;
    return std::nullopt;
  };
  for (;;) {
    BoundaryTraceProgress progress = replay_boundary_trace(known, x, y, settings);
    if (progress.complete()) return std::move(progress.traced);
    const int n = progress.traced.lattice_points;
    for (const LatticePoint& p : progress.missing)
      rates[p] = rate(lattice_coordinate(x, p.i, n), lattice_coordinate(y, p.j, n));
  }
}

}  // namespace bikeofc::analysis
