#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "gaplan/geometry/random.hpp"
#include "gaplan/world/laser.hpp"

namespace gaplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

TEST(LaserRay, DiscAtKnownDistances) {
  const Vec2 o{0, 0}, ux{1, 0};
  EXPECT_DOUBLE_EQ(rayDisc(o, ux, {5, 0}, 1.0), 4.0);
  // Off-axis by 0.6: the chord's half is sqrt(1 - 0.36) = 0.8, so 5 - 0.8.
  EXPECT_NEAR(rayDisc(o, ux, {5, 0.6}, 1.0), 4.2, 1e-15);
  EXPECT_EQ(rayDisc(o, ux, {-5, 0}, 1.0), kInf);   // behind
  EXPECT_EQ(rayDisc(o, ux, {5, 1.5}, 1.0), kInf);  // passes beside
  EXPECT_EQ(rayDisc(o, ux, {0.5, 0}, 1.0), 0.0);   // the sensor inside
  // Along the diagonal to a disc at (3, 4) (distance 5) of radius 0.5.
  EXPECT_NEAR(rayDisc(o, {0.6, 0.8}, {3, 4}, 0.5), 4.5, 1e-15);
}

TEST(LaserRay, SegmentAtKnownDistances) {
  const Vec2 o{0, 0};
  EXPECT_DOUBLE_EQ(raySegment(o, {1, 0}, {3, -1}, {3, 1}), 3.0);
  EXPECT_EQ(raySegment(o, {0, 1}, {3, -1}, {3, 1}), kInf);       // parallel, beside
  EXPECT_EQ(raySegment(o, {1, 0}, {3, 0.5}, {3, 1}), kInf);      // past its end
  EXPECT_EQ(raySegment(o, {-1, 0}, {3, -1}, {3, 1}), kInf);      // behind
  EXPECT_DOUBLE_EQ(raySegment(o, {1, 0}, {5, 0}, {2, 0}), 2.0);  // collinear: the nearer end
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(raySegment(o, {s, s}, {3, -1}, {3, 5}), 3.0 * std::sqrt(2.0), 1e-14);
}

OccupancyGrid oneCellGrid() {
  // 10 x 10 cells of 0.5 from the origin; cell (6, 2) = [3, 3.5] x [1, 1.5] occupied.
  OccupancyGrid g;
  g.resolution = 0.5;
  g.width = g.height = 10;
  g.occupied.assign(100, 0);
  g.occupied[2 * 10 + 6] = 1;
  return g;
}

TEST(LaserRay, GridCellAtKnownDistances) {
  const OccupancyGrid g = oneCellGrid();
  EXPECT_DOUBLE_EQ(rayGrid({0.25, 1.25}, {1, 0}, g, 10.0), 2.75);   // its left side at x = 3
  EXPECT_DOUBLE_EQ(rayGrid({4.75, 1.25}, {-1, 0}, g, 10.0), 1.25);  // its right side at 3.5
  EXPECT_DOUBLE_EQ(rayGrid({3.25, 4.0}, {0, -1}, g, 10.0), 2.5);    // its top at y = 1.5
  EXPECT_EQ(rayGrid({0.25, 1.25}, {0, 1}, g, 10.0), kInf);          // never crosses it
  EXPECT_EQ(rayGrid({0.25, 1.25}, {1, 0}, g, 2.7), kInf);           // beyond the limit
  EXPECT_DOUBLE_EQ(rayGrid({-2.0, 1.25}, {1, 0}, g, 10.0), 5.0);    // from outside the grid
  EXPECT_EQ(rayGrid({3.2, 1.2}, {1, 0}, g, 10.0), 0.0);             // from inside the cell
  // Diagonally from (2, 0) at 45 degrees: the line y = x - 2 enters the cell's bottom
  // at (3.0, 1.0): sqrt(2) away.
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(rayGrid({2.0, 0.0}, {s, s}, g, 10.0), std::sqrt(2.0), 1e-14);
}

TEST(LaserScanner, FourBeamsHitADiscByHeading) {
  LaserSpec spec;
  spec.beams = 4;  // at -pi, -pi/2, 0, pi/2 from the heading
  spec.range_noise = 0.0;
  spec.max_range = 10.0;
  LaserScanner scanner;
  scanner.reset(spec);
  SensingNoise noise;
  LaserScan scan;
  const std::vector<ScanDisc> discs{{{5, 0}, 1.0}, {{0, -20}, 1.0}};  // the second out of range
  scanner.scan({0, 0}, 0.0, discs, nullptr, noise, scan);
  ASSERT_EQ(scan.ranges.size(), 4u);
  EXPECT_EQ(scan.ranges[0], kInf);
  EXPECT_EQ(scan.ranges[1], kInf);
  EXPECT_DOUBLE_EQ(scan.ranges[2], 4.0);
  EXPECT_EQ(scan.ranges[3], kInf);
  EXPECT_NEAR(scan.points[2].x, 4.0, 1e-15);
  // Heading pi/2: the beam at -pi/2 from it now points along +x.
  scanner.scan({0, 0}, kPi / 2, discs, nullptr, noise, scan);
  EXPECT_NEAR(scan.ranges[1], 4.0, 1e-12);
  EXPECT_EQ(scan.ranges[2], kInf);
}

// Every beam of a scan against brute force: each beam tested against every disc, every
// polygon edge and the grid. The scanner tests each only in its sector.
TEST(LaserScanner, SectorsAgreeWithBruteForce) {
  for (const double fov : {2.0 * kPi, 4.0}) {
    LaserSpec spec;
    spec.beams = 721;
    spec.fov = fov;
    spec.range_noise = 0.0;
    spec.max_range = 8.0;
    LaserScanner scanner;
    scanner.reset(spec);
    Rng rng(7);
    std::vector<ScanDisc> discs;
    for (int i = 0; i < 30; ++i)
      discs.push_back({{rng.uniform(-9, 9), rng.uniform(-9, 9)}, rng.uniform(0.1, 1.0)});
    StaticMap m;
    m.polygons.push_back({{{2, 2}, {4, 2.5}, {3, 4}}});
    m.polygons.push_back({{{-6, -1}, {-5, -1}, {-5, 3}, {-6, 3}}});
    m.grid.origin = {-10, -10};
    m.grid.resolution = 0.25;
    m.grid.width = m.grid.height = 80;
    m.grid.occupied.assign(80 * 80, 0);
    for (int k = 0; k < 200; ++k) m.grid.occupied[rng.below(80 * 80)] = 1;
    SensingNoise noise;
    LaserScan scan;
    const Vec2 o{0.3, -0.2};
    const double heading = 0.7;
    scanner.scan(o, heading, discs, &m, noise, scan);
    int hits = 0;
    for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
      const double a = heading + spec.angleMin() + static_cast<double>(k) * spec.increment();
      const Vec2 u{std::cos(a), std::sin(a)};
      double best = kInf;
      for (const auto& d : discs) best = std::min(best, rayDisc(o, u, d.centre, d.radius));
      for (const auto& p : m.polygons)
        for (std::size_t i = 0; i < p.vertices.size(); ++i)
          best = std::min(best,
                          raySegment(o, u, p.vertices[i], p.vertices[(i + 1) % p.vertices.size()]));
      best = std::min(best, rayGrid(o, u, m.grid, spec.max_range));
      if (best > spec.max_range) best = kInf;
      if (std::isfinite(best)) ++hits;
      if (std::isfinite(best))
        EXPECT_NEAR(scan.ranges[k], best, 1e-9) << "beam " << k << " fov " << fov;
      else
        EXPECT_EQ(scan.ranges[k], kInf) << "beam " << k << " fov " << fov;
    }
    EXPECT_GT(hits, 100);  // the scene is not empty
  }
}

TEST(LaserScanner, SameSeedSameScanBitForBit) {
  LaserSpec spec;
  spec.range_noise = 0.05;
  spec.max_range = 6.0;
  LaserScanner scanner;
  scanner.reset(spec);
  const std::vector<ScanDisc> discs{{{2, 0}, 0.3}, {{-1, 2}, 0.5}, {{0, -3}, 0.3}};
  LaserScan a, b, c;
  SensingNoise na, nb, nc;
  na.reset(42);
  nb.reset(42);
  nc.reset(43);
  scanner.scan({0, 0}, 0.1, discs, nullptr, na, a);
  scanner.scan({0, 0}, 0.1, discs, nullptr, nb, b);
  scanner.scan({0, 0}, 0.1, discs, nullptr, nc, c);
  ASSERT_EQ(a.ranges.size(), b.ranges.size());
  int differ = 0;
  for (std::size_t k = 0; k < a.ranges.size(); ++k) {
    EXPECT_EQ(std::memcmp(&a.ranges[k], &b.ranges[k], sizeof(double)), 0) << k;
    if (a.hit(k)) differ += a.ranges[k] != c.ranges[k];
  }
  EXPECT_GT(differ, 10);  // another seed, other noise
  // The noise has the given sigma: 50 scans against the noiseless one.
  LaserSpec exact = spec;
  exact.range_noise = 0.0;
  LaserScanner clean;
  clean.reset(exact);
  LaserScan truth;
  SensingNoise unused;
  double sum2 = 0.0;
  int n = 0;
  for (int rep = 0; rep < 50; ++rep) {
    scanner.scan({0, 0}, 0.1, discs, nullptr, na, a);
    clean.scan({0, 0}, 0.1, discs, nullptr, unused, truth);
    for (std::size_t k = 0; k < a.ranges.size(); ++k)
      if (truth.hit(k)) {
        const double e = a.ranges[k] - truth.ranges[k];
        sum2 += e * e;
        ++n;
      }
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.005);
}

TEST(LaserSpec, ValidateNamesTheField) {
  LaserSpec s;
  EXPECT_EQ(s.validate(), "");
  s.beams = 0;
  EXPECT_EQ(s.validate().substr(0, 6), "beams:");
  s = {};
  s.fov = 7.0;
  EXPECT_EQ(s.validate().substr(0, 4), "fov:");
  s = {};
  s.range_noise = -1;
  EXPECT_EQ(s.validate().substr(0, 12), "range_noise:");
  s = {};
  s.max_range = 0;
  EXPECT_EQ(s.validate().substr(0, 10), "max_range:");
}

}  // namespace
}  // namespace gaplan
