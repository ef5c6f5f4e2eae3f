#include <gtest/gtest.h>

#include <cmath>

#include "gaplan/world/sensing.hpp"
#include "gaplan/world/tracker.hpp"

namespace gaplan {
namespace {

TrackerParams handParams() {
  TrackerParams p;
  p.measurement_sigma = 1.0;  // r = 1
  p.accel_sigma = 0.0;        // q = 0
  p.birth_speed_sigma = 2.0;  // vv = 4 at birth
  p.max_coast = 2;
  return p;
}

TEST(Kalman, OnePredictAndUpdateByHand) {
  const TrackerParams p = handParams();
  KalmanTrack k;
  k.start(0.0, {0.0, 0.0}, p);  // C = [1 0; 0 4]
  k.predict(1.0, p);
  // F C F' = [1 + 4, 4; 4, 4] = [5 4; 4 4].
  EXPECT_DOUBLE_EQ(k.covariance().pp, 5.0);
  EXPECT_DOUBLE_EQ(k.covariance().pv, 4.0);
  EXPECT_DOUBLE_EQ(k.covariance().vv, 4.0);
  k.update({2.0, -1.0}, p);
  // S = 5 + 1 = 6, K = [5/6, 4/6]; innovation (2, -1):
  // x = (5/3, -5/6), v = (4/3, -2/3); C = [5/6, 2/3; 2/3, 4 - 16/6 = 4/3].
  EXPECT_NEAR(k.position().x, 5.0 / 3.0, 1e-15);
  EXPECT_NEAR(k.position().y, -5.0 / 6.0, 1e-15);
  EXPECT_NEAR(k.velocity().x, 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(k.velocity().y, -2.0 / 3.0, 1e-15);
  EXPECT_NEAR(k.covariance().pp, 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(k.covariance().pv, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(k.covariance().vv, 4.0 / 3.0, 1e-15);
}

TEST(Kalman, APredictFromACorrelatedStateCarriesTheCrossTerm) {
  // From the state above after its update (x = (5/3, -5/6), v = (4/3, -2/3),
  // C = [5/6 2/3; 2/3 4/3]), one more second with q = 0: pp = 5/6 + 2 (2/3) + 4/3 = 7/2,
  // pv = 2/3 + 4/3 = 2, vv = 4/3; the position moves on by v to (3, -3/2).
  const TrackerParams p = handParams();
  KalmanTrack k;
  k.start(0.0, {0.0, 0.0}, p);
  k.predict(1.0, p);
  k.update({2.0, -1.0}, p);
  k.predict(2.0, p);
  EXPECT_NEAR(k.covariance().pp, 3.5, 1e-14);
  EXPECT_NEAR(k.covariance().pv, 2.0, 1e-14);
  EXPECT_NEAR(k.covariance().vv, 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(k.position().x, 3.0, 1e-14);
  EXPECT_NEAR(k.position().y, -1.5, 1e-14);
}

TEST(Kalman, ProcessNoiseByHand) {
  TrackerParams p = handParams();
  p.accel_sigma = 0.5;  // q = 0.25
  KalmanTrack k;
  k.start(1.0, {3.0, 4.0}, p);
  k.predict(3.0, p);  // dt = 2
  // pp = 1 + 4 x 4 + q 8 / 3 = 17 + 2/3; pv = 2 x 4 + q 4 / 2 = 8.5; vv = 4 + q 2 = 4.5.
  EXPECT_NEAR(k.covariance().pp, 17.0 + 2.0 / 3.0, 1e-14);
  EXPECT_DOUBLE_EQ(k.covariance().pv, 8.5);
  EXPECT_DOUBLE_EQ(k.covariance().vv, 4.5);
  EXPECT_EQ(k.position(), (Vec2{3.0, 4.0}));  // at rest since birth
  EXPECT_DOUBLE_EQ(k.time(), 3.0);
}

TEST(Kalman, ConvergesToTheTrueVelocityOnNoiseFreeData) {
  TrackerParams p;
  p.measurement_sigma = 0.05;
  p.accel_sigma = 0.3;
  const Vec2 p0{-2.0, 7.0}, v{1.2, -0.4};
  const double dt = 0.4;
  KalmanTrack k;
  k.start(0.0, p0, p);
  for (int i = 1; i <= 60; ++i) {
    k.predict(i * dt, p);
    k.update(p0 + v * (i * dt), p);
  }
  EXPECT_NEAR(k.velocity().x, v.x, 1e-9);
  EXPECT_NEAR(k.velocity().y, v.y, 1e-9);
  EXPECT_NEAR(k.position().x, p0.x + v.x * 24.0, 1e-9);
  // The steady state is uncertain by less than the detections are.
  EXPECT_LT(k.covariance().pp, 0.05 * 0.05);
}

TEST(Kalman, TheSecondDetectionGivesTheTwoPointStart) {
  TrackerParams p = handParams();
  p.measurement_sigma = 0.1;  // r = 0.01
  p.accel_sigma = 0.3;        // q = 0.09
  KalmanTrack k;
  k.start(2.0, {1.0, 1.0}, p);
  EXPECT_EQ(k.detections(), 1);
  // Seen once: at rest, its disc growing at birth_speed_sigma: sigma(a) = sqrt(r + 4 a^2).
  EXPECT_DOUBLE_EQ(predictedSigma(k.covariance(), 0.5), std::sqrt(0.01 + 4.0 * 0.25));
  k.startFromTwo(2.5, {1.3, 0.9}, p);
  EXPECT_EQ(k.detections(), 2);
  // v = (0.3, -0.1) / 0.5; pp = r, pv = r / dt = 0.02, vv = 2 r / dt^2 + q dt / 3
  // = 0.08 + 0.015.
  EXPECT_DOUBLE_EQ(k.time(), 2.5);
  EXPECT_EQ(k.position(), (Vec2{1.3, 0.9}));
  EXPECT_NEAR(k.velocity().x, 0.6, 1e-14);
  EXPECT_NEAR(k.velocity().y, -0.2, 1e-14);
  EXPECT_DOUBLE_EQ(k.covariance().pp, 0.01);
  EXPECT_DOUBLE_EQ(k.covariance().pv, 0.02);
  EXPECT_NEAR(k.covariance().vv, 0.095, 1e-15);
}

TEST(Tracker, ANewTrackMovesFromItsSecondDetection) {
  const TrackerParams p = handParams();
  Tracker tr;
  tr.reset(1, p);
  tr.measure(0, 7, 0.0, {0.0, 0.0});
  tr.endCycle();
  EXPECT_EQ(tr.estimate(0, 0.0).velocity, (Vec2{}));
  tr.endCycle();  // a dropout between the two: the gap is 2 s
  tr.measure(0, 7, 2.0, {3.0, -1.0});
  tr.endCycle();
  const TrackEstimate e = tr.estimate(0, 2.0);
  EXPECT_EQ(e.position, (Vec2{3.0, -1.0}));
  EXPECT_EQ(e.velocity, (Vec2{1.5, -0.5}));
  EXPECT_DOUBLE_EQ(e.covariance.vv, 2.0 / 4.0);  // 2 r / dt^2, q = 0
  // The third is a Kalman update from there (predicted 1 s on: (4.5, -1.5)).
  tr.measure(0, 7, 3.0, {4.5, -1.5});
  tr.endCycle();
  EXPECT_EQ(tr.estimate(0, 3.0).velocity, (Vec2{1.5, -0.5}));
}

TEST(Tracker, CoastsThroughDropoutsThenDeletes) {
  const TrackerParams p = handParams();  // max_coast 2
  Tracker tr;
  tr.reset(3, p);
  tr.measure(1, 42, 0.0, {0.0, 0.0});
  tr.endCycle();
  tr.measure(1, 42, 1.0, {1.0, 0.0});
  tr.endCycle();
  ASSERT_EQ(tr.live().size(), 1u);
  const TrackEstimate now = tr.estimate(1, 1.0);
  EXPECT_EQ(now.id, 42);
  // Two missed cycles: alive, predicted on, ever less sure.
  double last_pp = now.covariance.pp;
  for (int miss = 1; miss <= 2; ++miss) {
    tr.endCycle();
    ASSERT_EQ(tr.live().size(), 1u) << miss;
    EXPECT_EQ(tr.missed(1), miss);
    const TrackEstimate e = tr.estimate(1, 1.0 + miss);
    EXPECT_GT(e.covariance.pp, last_pp);
    last_pp = e.covariance.pp;
    // Coasting keeps the velocity: the position moves on by it.
    EXPECT_NEAR(e.position.x, now.position.x + now.velocity.x * miss, 1e-12);
  }
  tr.endCycle();  // the third miss: deleted
  EXPECT_TRUE(tr.live().empty());
  EXPECT_FALSE(tr.alive(1));
  // A detection after deletion is a new birth, at rest.
  tr.measure(1, 42, 5.0, {9.0, 0.0});
  tr.endCycle();
  EXPECT_EQ(tr.estimate(1, 5.0).velocity, (Vec2{}));
}

TEST(Tracker, LiveTracksAreInSlotOrder) {
  Tracker tr;
  tr.reset(5, handParams());
  for (const std::size_t i : {4u, 0u, 2u})
    tr.measure(i, static_cast<std::int64_t>(10 + i), 0.0, {});
  tr.endCycle();
  EXPECT_EQ(tr.live(), (std::vector<std::uint32_t>{0, 2, 4}));
}

TEST(Tracker, ALateDetectionIsPredictedToThePlanningTime) {
  // Detections taken one cycle before they are read: the estimate at the reading time
  // is the filter's state carried forward by its velocity.
  TrackerParams p;
  p.measurement_sigma = 0.01;
  p.accel_sigma = 0.1;
  Tracker tr;
  tr.reset(1, p);
  const Vec2 v{0.5, 0.25};
  for (int k = 0; k < 40; ++k) {
    tr.measure(0, 1, k - 1.0, v * (k - 1.0));  // taken at k - 1, read at k
    tr.endCycle();
  }
  const TrackEstimate e = tr.estimate(0, 39.0);
  EXPECT_NEAR(e.position.x, v.x * 39.0, 1e-6);
  EXPECT_NEAR(e.position.y, v.y * 39.0, 1e-6);
  // One second of prediction on top of the filtered state's uncertainty.
  EXPECT_GT(e.covariance.pp, 0.0);
}

TEST(SensingNoise, SameSeedSameDraws) {
  SensingNoise a, b, c;
  a.reset(7);
  b.reset(7);
  c.reset(8);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 x = a.jitter(0.1), y = b.jitter(0.1), z = c.jitter(0.1);
    EXPECT_EQ(x, y);
    differs = differs || !(x == z);
    EXPECT_EQ(a.dropped(0.3), b.dropped(0.3));
    c.dropped(0.3);
  }
  EXPECT_TRUE(differs);
  // No draw at all for zero noise or zero dropout: the stream is unchanged.
  a.jitter(0.0);
  a.dropped(0.0);
  EXPECT_EQ(a.jitter(1.0), b.jitter(1.0));
}

TEST(SensingNoise, GaussianWithTheGivenSigma) {
  SensingNoise n;
  n.reset(1);
  const int kN = 200000;
  double sx = 0, sxx = 0, syy = 0, sxy = 0;
  int dropped = 0;
  for (int i = 0; i < kN; ++i) {
    const Vec2 g = n.jitter(0.5);
    sx += g.x;
    sxx += g.x * g.x;
    syy += g.y * g.y;
    sxy += g.x * g.y;
    dropped += n.dropped(0.1) ? 1 : 0;
  }
  // Seed 1 fixed: these hold for its draws (and any fair generator within ~4 sigma).
  EXPECT_NEAR(sx / kN, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sxx / kN), 0.5, 0.005);
  EXPECT_NEAR(std::sqrt(syy / kN), 0.5, 0.005);
  EXPECT_NEAR(sxy / kN, 0.0, 0.005);
  EXPECT_NEAR(dropped / double(kN), 0.1, 0.003);
}

TEST(Observation, PredictedSigmaClosedForm) {
  const AxisCovariance c{0.04, 0.01, 0.09};
  // sqrt(0.04 + 2 x 0.01 x 2 + 0.09 x 4) = sqrt(0.44).
  EXPECT_DOUBLE_EQ(predictedSigma(c, 2.0), std::sqrt(0.44));
  EXPECT_EQ(predictedSigma(AxisCovariance{}, 5.0), 0.0);
}

TEST(KalmanTrack, AnOverflowedStateStartsAgainFromTheDetection) {
  // A process noise near the double's range (a tiny time step makes accel_sigma huge):
  // the prediction's covariance overflows, the gain is inf / inf; the track restarts.
  TrackerParams p;
  p.accel_sigma = 1e200;
  KalmanTrack k;
  k.start(0.0, {1.0, 2.0}, p);
  k.predict(1.0, p);
  k.update({3.0, 4.0}, p);
  EXPECT_EQ(k.position(), (Vec2{3.0, 4.0}));
  EXPECT_EQ(k.velocity(), (Vec2{0.0, 0.0}));
  EXPECT_TRUE(std::isfinite(k.covariance().pp) && std::isfinite(k.covariance().vv));
}

}  // namespace
}  // namespace gaplan
