#include "gaplan/suite/crowds.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "gaplan/geometry/random.hpp"

namespace gaplan {
namespace {

std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

const std::vector<CrowdScene>& crowdScenes() {
  static const std::vector<CrowdScene> kScenes = {
      {"biwi_eth", {10.0 / 15.0, 10.0}}, {"biwi_hotel", {0.4, 10.0}},
      {"crowds_zara01", {0.4, 10.0}},    {"crowds_zara02", {0.4, 10.0}},
      {"students003", {0.4, 10.0}},
  };
  return kScenes;
}

CrowdWindow crowdsWindow(const PedestrianRecording& rec, int run) {
  using P = CrowdsSuiteParams;
  CrowdWindow w;
  const double span = rec.end - rec.begin - P::kWindowSeconds;
  if (span <= 0.0) {
    w.from = rec.begin;
    w.to = rec.end;
    return w;
  }
  const double dt = rec.clock.frame_seconds;
  const auto frames = static_cast<long long>(std::floor(span / dt));  // window starts 0 .. frames
  const double u = std::fmod(0.5 + static_cast<double>(run) * 0.6180339887498949, 1.0);
  const long long k0 =
      std::min(frames, static_cast<long long>(std::floor(u * static_cast<double>(frames + 1))));
  const long long stride = std::max(1LL, static_cast<long long>(std::llround(5.0 / dt)));
  long long k = k0;
  const long long tries = frames / stride + 1;
  bool found = false;
  for (long long i = 0; i < tries && !found; ++i) {
    const double from = rec.begin + static_cast<double>(k) * dt;
    found = flowDirection(rec, from, from + P::kWindowSeconds).walkers >= P::kMinPedestrians;
    if (!found) k = (k + stride) % (frames + 1);
  }
  if (!found) k = k0;
  w.from = rec.begin + static_cast<double>(k) * dt;
  w.to = w.from + P::kWindowSeconds;
  return w;
}

Scenario crowdsRunScenario(const PedestrianRecording& rec, int run) {
  const CrowdWindow w = crowdsWindow(rec, run);
  Scenario s = crowdScenario(rec, w);
  s.name = fmt::format("crowds-{}-run{}-t{:.2f}-{:.2f}", rec.name, run, w.from, w.to);
  s.planner.seed = Rng::mix(fnv1a(rec.name), 0xc40d5, static_cast<std::uint64_t>(run)) >> 16;
  return s;
}

CrowdsSuite crowdsSuite(const std::vector<PedestrianRecording>& recordings, int runs_per_scene) {
  CrowdsSuite out;
  for (const auto& rec : recordings) {
    CrowdsRow row;
    row.label = rec.name;
    for (int i = 0; i < runs_per_scene; ++i) row.runs.push_back(crowdsRunScenario(rec, i));
    out.rows.push_back(std::move(row));
  }
  return out;
}

SuiteDef crowdsSuiteDef(std::vector<PedestrianRecording> recordings, std::uint64_t seed) {
  auto recs = std::make_shared<const std::vector<PedestrianRecording>>(std::move(recordings));
  SuiteDef suite;
  suite.name = "crowds";
  suite.seed = seed;
  for (const auto& r : *recs) suite.rows.push_back({r.name, 0, 0.0});
  suite.make = [recs](std::size_t row, int run) { return crowdsRunScenario((*recs)[row], run); };
  suite.noisy_position_noise = 0.05;  // m
  // A TurtleBot-like base at the crowd robot's 1.5 m/s: 2 rad/s, 1 m/s^2; the turn rate
  // reaches its limit within one 0.4 s step.
  suite.unicycle = {2.0, 1.0, 5.0};
  return suite;
}

}  // namespace gaplan
