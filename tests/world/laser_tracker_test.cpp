#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <vector>

#include "gaplan/geometry/random.hpp"
#include "gaplan/world/assignment.hpp"
#include "gaplan/world/laser.hpp"
#include "gaplan/world/laser_perception.hpp"
#include "gaplan/world/laser_tracker.hpp"
#include "gaplan/world/scan_clusters.hpp"

namespace gaplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// A full-circle scan from the origin at heading 0 with these ranges.
LaserScan handScan(const std::vector<double>& ranges) {
  LaserScan s;
  const int n = static_cast<int>(ranges.size());
  s.angle_min = -kPi;
  s.increment = 2.0 * kPi / n;
  s.max_range = 10.0;
  s.full_circle = true;
  s.ranges = ranges;
  s.points.resize(ranges.size());
  for (int k = 0; k < n; ++k) {
    const double a = s.angle_min + k * s.increment;
    if (std::isfinite(ranges[k])) s.points[k] = Vec2{std::cos(a), std::sin(a)} * ranges[k];
  }
  return s;
}

TEST(ScanClusters, HandPlacedPointsAndTheSeam) {
  // 8 beams 45 degrees apart at -pi, -3pi/4, ..., 3pi/4. Neighbours at range 2 lie
  // 2 x 2 sin(22.5 deg) = 1.53 apart: linked by a gap of 2. Beams 2 and 6 return nothing,
  // so the clusters are {3, 4, 5} and {7, 0, 1} (across the seam between 7 and 0).
  const LaserScan scan = handScan({2, 2, kInf, 2, 2, 2, kInf, 2});
  ScanClusterParams p;
  p.gap = 2.0;
  p.gap_beams = 0.0;
  p.max_radius = 10.0;
  ScanClusterer c;
  c.reset(8);
  c.extract(scan, nullptr, p);
  ASSERT_EQ(c.clusters().size(), 2u);
  EXPECT_EQ(c.clusters()[0].count, 3u);
  EXPECT_EQ(c.clusters()[1].count, 3u);
  const auto second = c.pointsOf(c.clusters()[1]);
  EXPECT_EQ(second[0], scan.points[7]);
  EXPECT_EQ(second[1], scan.points[0]);
  EXPECT_EQ(second[2], scan.points[1]);
  // A gap of 1.5 cuts every pair: six clusters of one point.
  p.gap = 1.5;
  c.extract(scan, nullptr, p);
  EXPECT_EQ(c.clusters().size(), 6u);
  // The first cluster's disc: beams at -pi/4, 0, pi/4, range 2. The chord between its ends
  // is 2 x 2 sin(pi/4) = 2 sqrt(2); the radius half of it plus half a beam's spacing at
  // range 2 (0.5 x 2 x pi/4), and the centre that far behind the nearest return, on the
  // bearing of the chord's middle (0).
  p.gap = 2.0;
  c.extract(scan, nullptr, p);
  const ScanCluster& k = c.clusters()[0];
  const double r = std::sqrt(2.0) + kPi / 4;
  EXPECT_NEAR(k.radius, r, 1e-12);
  EXPECT_NEAR(k.centre.x, 2.0 + r, 1e-12);
  EXPECT_NEAR(k.centre.y, 0.0, 1e-12);
  EXPECT_FALSE(k.wide);
  p.max_radius = 1.0;  // a chord of 2.83 is wider than any disc of radius 1
  c.extract(scan, nullptr, p);
  EXPECT_TRUE(c.clusters()[0].wide);
}

TEST(ScanClusters, ADiscIsFoundWhereItIs) {
  // 720 noiseless beams at a disc of radius 0.3 at (3, 1): the estimate within a beam's
  // spacing at that range (3.16 x 0.0087 = 0.028).
  LaserSpec spec;
  spec.range_noise = 0.0;
  spec.max_range = 6.0;
  LaserScanner scanner;
  scanner.reset(spec);
  SensingNoise noise;
  LaserScan scan;
  const std::vector<ScanDisc> discs{{{3, 1}, 0.3}};
  scanner.scan({0, 0}, 0.0, discs, nullptr, noise, scan);
  ScanClusterer c;
  c.reset(720);
  c.extract(scan, nullptr, {});
  ASSERT_EQ(c.clusters().size(), 1u);
  EXPECT_NEAR(c.clusters()[0].centre.x, 3.0, 0.028);
  EXPECT_NEAR(c.clusters()[0].centre.y, 1.0, 0.028);
  EXPECT_NEAR(c.clusters()[0].radius, 0.3, 0.028);
}

TEST(ScanClusters, ReturnsOnTheMapAreDropped) {
  // A wall of grid cells along x = 4 (cells of 0.5, column 8 of a grid from (-5, -5)) and
  // a disc of radius 0.3 at (2, 0) in front of it: the wall's returns are the map's and
  // dropped, the disc's cluster stays, and so do its returns.
  StaticMap m;
  m.grid.origin = {-5, -5};
  m.grid.resolution = 0.5;
  m.grid.width = m.grid.height = 20;
  m.grid.occupied.assign(400, 0);
  for (int y = 0; y < 20; ++y) m.grid.occupied[y * 20 + 18] = 1;  // x in [4, 4.5]
  LaserSpec spec;
  spec.range_noise = 0.01;
  spec.max_range = 6.0;
  LaserScanner scanner;
  scanner.reset(spec);
  SensingNoise noise;
  noise.reset(3);
  LaserScan scan;
  const std::vector<ScanDisc> discs{{{2, 0}, 0.3}};
  scanner.scan({0, 0}, 0.0, discs, &m, noise, scan);
  ScanClusterer c;
  c.reset(720);
  ScanClusterParams p;
  p.map_tolerance = 0.05;
  c.extract(scan, &m, p);
  EXPECT_GT(c.onMap(), 50u);  // the wall
  ASSERT_EQ(c.clusters().size(), 1u);
  EXPECT_NEAR(c.clusters()[0].centre.x, 2.0, 0.05);
  // Without the map the wall is a cluster too (wider than any disc).
  c.extract(scan, nullptr, p);
  ASSERT_GE(c.clusters().size(), 2u);
  EXPECT_TRUE(std::any_of(c.clusters().begin(), c.clusters().end(),
                          [](const ScanCluster& k) { return k.wide; }));
}

// The best assignment by trying every one.
double bruteForce(const std::vector<double>& cost, int rows, int cols) {
  std::vector<int> perm(static_cast<std::size_t>(cols));
  std::iota(perm.begin(), perm.end(), 0);
  double best = kInf;
  do {
    double sum = 0;
    for (int i = 0; i < rows; ++i) sum += cost[i * cols + perm[i]];
    best = std::min(best, sum);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Assignment, OptimalAgainstBruteForce) {
  Rng rng(5);
  Assignment a;
  std::vector<int> match;
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + rng.belowInt(5), cols = rows + rng.belowInt(3);
    std::vector<double> cost(static_cast<std::size_t>(rows * cols));
    for (double& c : cost) c = std::floor(rng.uniform(0, 10));  // ties too
    const double total = a.solve(cost, rows, cols, match);
    EXPECT_DOUBLE_EQ(total, bruteForce(cost, rows, cols));
    std::vector<int> used(static_cast<std::size_t>(cols), 0);
    double sum = 0;
    for (int i = 0; i < rows; ++i) {
      ASSERT_GE(match[i], 0);
      EXPECT_EQ(used[match[i]]++, 0);  // each column once
      sum += cost[i * cols + match[i]];
    }
    EXPECT_DOUBLE_EQ(sum, total);
  }
  EXPECT_EQ(a.solve(std::vector<double>(6, 1.0), 3, 2, match), kInf);  // rows > cols
}

LaserTrackerParams handTrackerParams() {
  LaserTrackerParams p;
  p.filter.measurement_sigma = 0.1;
  p.filter.accel_sigma = 0.5;
  p.filter.birth_speed_sigma = 2.0;
  p.filter.max_coast = 2;  // M: a confirmed track dies on its third miss in a row
  p.gate = 9.21;
  p.confirm_hits = 3;  // N
  return p;
}

TEST(LaserTracker, BirthAfterNHitsAndTheTwoPointStart) {
  LaserTracker tr;
  const LaserTrackerParams p = handTrackerParams();
  tr.reset(p);
  std::vector<LaserDetection> d{{{0, 0}, 0.3}};
  tr.step(0.0, d);
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_EQ(tr.tracks()[0].id, 1);
  EXPECT_FALSE(tr.tracks()[0].confirmed);
  EXPECT_EQ(tr.trackOf(0), 0);
  d[0].centre = {0.5, 0};
  tr.step(0.5, d);
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_FALSE(tr.tracks()[0].confirmed);  // 2 hits of 3
  // The two-point start: v = (0.5 - 0) / 0.5 = 1; r = 0.01, q = 0.25, dt = 0.5:
  // pp = r = 0.01, pv = r / dt = 0.02, vv = 2 r / dt^2 + q dt / 3 = 0.08 + 0.041666...
  const KalmanTrack& k = tr.tracks()[0].filter;
  EXPECT_DOUBLE_EQ(k.velocity().x, 1.0);
  EXPECT_DOUBLE_EQ(k.covariance().pp, 0.01);
  EXPECT_DOUBLE_EQ(k.covariance().pv, 0.02);
  EXPECT_NEAR(k.covariance().vv, 0.08 + 0.25 * 0.5 / 3.0, 1e-15);
  d[0].centre = {1.0, 0};
  tr.step(1.0, d);
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_TRUE(tr.tracks()[0].confirmed);  // the third hit
  EXPECT_EQ(tr.tracks()[0].id, 1);
}

TEST(LaserTracker, DeathAfterMMissesAndTentativeOnTheFirst) {
  LaserTracker tr;
  tr.reset(handTrackerParams());
  std::vector<LaserDetection> d{{{0, 0}, 0.3}};
  for (int k = 0; k < 3; ++k) {
    d[0].centre = {0.5 * k, 0};
    tr.step(0.5 * k, d);
  }
  ASSERT_TRUE(tr.tracks()[0].confirmed);
  const std::vector<LaserDetection> none;
  tr.step(1.5, none);  // miss 1
  tr.step(2.0, none);  // miss 2 = max_coast: still coasting
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_EQ(tr.tracks()[0].misses, 2);
  // It coasted on its velocity: predicted to 2.0 it is at 2.0 (1.0 at t = 1, 1 unit / s).
  EXPECT_NEAR(tr.estimate(tr.tracks()[0], 2.0).position.x, 2.0, 1e-9);
  tr.step(2.5, none);  // miss 3: deleted
  EXPECT_TRUE(tr.tracks().empty());
  // A tentative track dies on its first miss.
  tr.step(3.0, d);
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_EQ(tr.tracks()[0].id, 2);
  tr.step(3.5, none);
  EXPECT_TRUE(tr.tracks().empty());
}

TEST(LaserTracker, TwoCrossingTracksKeepTheirIdentities) {
  // A walks (-2, -2) -> (2, 2), B (-2, 2) -> (2, -2), both at (1, +-1) units / s, seen
  // every 0.5 s in the order B, A. At t = 2 they meet at the origin (B 0.05 beside A).
  // Only the velocity tells them apart after the meeting: pairing by last position would
  // give either track either detection there.
  LaserTracker tr;
  tr.reset(handTrackerParams());
  for (int k = 0; k <= 8; ++k) {
    const double t = 0.5 * k;
    const Vec2 a{-2.0 + t, -2.0 + t}, b{-2.0 + t + 0.05, 2.0 - t};
    const std::vector<LaserDetection> d{{b, 0.3}, {a, 0.3}};
    tr.step(t, d);
    ASSERT_EQ(tr.tracks().size(), 2u) << t;
    // Track 1 was born on B (listed first), track 2 on A.
    EXPECT_EQ(tr.tracks()[static_cast<std::size_t>(tr.trackOf(0))].id, 1) << t;
    EXPECT_EQ(tr.tracks()[static_cast<std::size_t>(tr.trackOf(1))].id, 2) << t;
  }
  const TrackEstimate a = tr.estimate(tr.tracks()[1], 4.0);
  EXPECT_NEAR(a.velocity.x, 1.0, 0.05);
  EXPECT_NEAR(a.velocity.y, 1.0, 0.05);
}

TEST(LaserTracker, GlobalAssignmentBeatsGreedyNearest) {
  // Two tracks at rest, converged at x = 0 and x = 1 (many hits there); then detections at
  // 0.6 and 1.7 with a gate whose radius is 0.75. Greedy nearest pairs (track 2, 0.6) first
  // (0.4 away) and leaves track 1 (1.7 away, outside its gate) unpaired; the optimum pairs
  // track 1 with 0.6 and track 2 with 1.7 (0.6 and 0.7: both inside).
  LaserTrackerParams p = handTrackerParams();
  p.filter.accel_sigma = 0.0;
  p.filter.measurement_sigma = 0.25;
  p.gate = 9.0;  // 3 sigmas: 0.75 around a prediction of variance ~0
  LaserTracker tr;
  tr.reset(p);
  for (int k = 0; k < 30; ++k) {
    const std::vector<LaserDetection> d{{{0, 0}, 0.3}, {{1, 0}, 0.3}};
    tr.step(0.1 * k, d);
  }
  ASSERT_EQ(tr.tracks().size(), 2u);
  const std::vector<LaserDetection> d{{{0.6, 0}, 0.3}, {{1.7, 0}, 0.3}};
  tr.step(3.0, d);
  ASSERT_EQ(tr.tracks().size(), 2u);  // nobody missed, nobody born
  EXPECT_EQ(tr.tracks()[static_cast<std::size_t>(tr.trackOf(0))].id, 1);
  EXPECT_EQ(tr.tracks()[static_cast<std::size_t>(tr.trackOf(1))].id, 2);
}

TEST(LaserTracker, OutsideTheGateIsANewTrack) {
  LaserTracker tr;
  LaserTrackerParams p = handTrackerParams();
  p.min_gate = 0.5;
  tr.reset(p);
  for (int k = 0; k < 10; ++k) tr.step(0.5 * k, std::vector<LaserDetection>{{{0, 0}, 0.3}});
  EXPECT_LT(tr.pairCost({0, 0}, 0.0, {0.49, 0}), kInf);  // inside min_gate
  EXPECT_EQ(tr.pairCost({0, 0}, 0.0, {0.51, 0}), kInf);
  tr.step(5.0, std::vector<LaserDetection>{{{3, 0}, 0.3}});
  ASSERT_EQ(tr.tracks().size(), 2u);  // the old one coasts, the detection is newborn
  EXPECT_EQ(tr.tracks()[1].id, 2);
  EXPECT_EQ(tr.tracks()[0].misses, 1);
}

// The perception at 720 beams: a walker becomes a moving disc after three scans; a disc
// standing still stays static points; nothing of it comes from the truth but the scan.
TEST(LaserPerception, MovingIsADiscStandingIsStaticPoints) {
  LaserSpec spec;
  spec.range_noise = 0.01;
  spec.max_range = 6.0;
  LaserScanner scanner;
  scanner.reset(spec);
  SensingNoise noise;
  noise.reset(11);
  LaserPerceptionParams p;
  p.tracks = handTrackerParams();
  p.tracks.min_gate = 0.3;
  p.static_speed = 0.1;
  p.point_spacing = 0.0;
  LaserPerception per;
  per.reset(720, p);
  LaserScan scan;
  for (int k = 0; k < 4; ++k) {
    const double t = 0.4 * k;
    const std::vector<ScanDisc> discs{{{2.0, -1.0 + 0.5 * t}, 0.3}, {{-2, 0}, 0.3}};
    scanner.scan({0, 0}, 0.0, discs, nullptr, noise, scan);
    per.update(scan, t, nullptr);
    if (k < 2) {
      EXPECT_TRUE(per.obstacles().empty()) << k;  // tentative: static points only
    }
  }
  ASSERT_EQ(per.obstacles().size(), 1u);
  const ObservedObstacle& o = per.obstacles()[0];
  EXPECT_NEAR(o.position.x, 2.0, 0.05);
  EXPECT_NEAR(o.position.y, -1.0 + 0.5 * 1.2, 0.05);
  EXPECT_NEAR(o.velocity.y, 0.5, 0.15);
  EXPECT_GT(o.covariance.pp, 0.0);
  // The standing disc's returns are the static points, all on its near side.
  ASSERT_FALSE(per.staticPoints().empty());
  for (const Vec2 q : per.staticPoints()) EXPECT_NEAR(distance(q, {-2, 0}), 0.3, 0.05);
}

}  // namespace
}  // namespace gaplan
