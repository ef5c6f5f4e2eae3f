// gaplan merge against hostile shards (issue 14, item 7): every attack is refused
// with one message "FILE: /json/pointer: what", and real shards still merge into
// exactly the unsharded result.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "gaplan/io/bench_io.hpp"
#include "gaplan/suite/harness.hpp"
#include "gaplan/suite/table1.hpp"

namespace gaplan {
namespace {

using json = nlohmann::ordered_json;

BenchResult runShard(int k, int m) {
  std::vector<PlannerVariant> planners(2);
  EXPECT_EQ(parsePlannerVariant("straight", planners[0]), "");
  EXPECT_EQ(parsePlannerVariant("dwa", planners[1]), "");
  BenchOptions opt;
  opt.runs = 3;
  opt.shard_index = k;
  opt.shard_count = m;
  BenchResult out;
  EXPECT_EQ(runBench(table1Suite(5, {20, 80}), planners, opt, out), "");
  return out;
}

// The sweep of 3 runs over rows 20 and 80, whole and as shards 0/2, 1/2 and 1/4.
class MergeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    whole_ = new std::string(benchToJson(runShard(0, 1)));
    s0_ = new std::string(benchToJson(runShard(0, 2)));
    s1_ = new std::string(benchToJson(runShard(1, 2)));
    q1_ = new std::string(benchToJson(runShard(1, 4)));
  }
  static void TearDownTestSuite() {
    delete whole_;
    delete s0_;
    delete s1_;
    delete q1_;
  }
  static json j(const std::string* text) { return json::parse(*text); }

  // Merges texts named a.json, b.json, ...; the error ("" when merged).
  static std::string merge(const std::vector<std::string>& texts, BenchResult* out = nullptr) {
    std::vector<BenchResult> parts;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < texts.size(); ++i) {
      names.push_back(std::string(1, static_cast<char>('a' + i)) + ".json");
      LoadedBench l = benchFromJson(texts[i], names.back());
      if (!l.error.empty()) return l.error;
      parts.push_back(std::move(l.bench));
    }
    BenchResult merged;
    std::string e = mergeBench(parts, names, merged);
    if (out) *out = merged;
    return e;
  }
  static std::string merge(const json& a, const json& b) { return merge({a.dump(), b.dump()}); }

  // The file another gaplan (another seed, suite, version, planners) would have written:
  // read, changed, written again, so that its checksum fits.
  template <class Edit>
  static json rewritten(const std::string* text, Edit edit) {
    LoadedBench l = benchFromJson(*text, "x.json");
    EXPECT_EQ(l.error, "");
    edit(l.bench);
    return json::parse(benchToJson(l.bench));
  }

  static std::string* whole_;
  static std::string* s0_;
  static std::string* s1_;
  static std::string* q1_;
};
std::string* MergeTest::whole_ = nullptr;
std::string* MergeTest::s0_ = nullptr;
std::string* MergeTest::s1_ = nullptr;
std::string* MergeTest::q1_ = nullptr;

json withoutTimings(json v) {
  if (v.is_object()) {
    json o = json::object();
    for (auto& [k, x] : v.items())
      if (k != "plan_ms" && k != "checksum")
        o[k] = withoutTimings(x);  // the checksum covers the timings
    return o;
  }
  if (v.is_array())
    for (auto& x : v) x = withoutTimings(x);
  return v;
}

TEST_F(MergeTest, ShardsInAnyOrderGiveTheWholeSweep) {
  BenchResult merged;
  ASSERT_EQ(merge({*s1_, *s0_}, &merged), "");
  EXPECT_EQ(withoutTimings(json::parse(benchToJson(merged))), withoutTimings(j(whole_)));
  ASSERT_EQ(merge({*whole_}, &merged), "");  // a whole sweep is its own merge
  EXPECT_EQ(benchToJson(merged), *whole_);
}

TEST_F(MergeTest, NewKeysComeAfterTheOldOnes) {
  std::vector<std::string> keys;
  const json top = j(s1_);
  for (const auto& [k, v] : top.items()) keys.push_back(k);
  // An exact, holonomic sweep writes neither "sensing" nor "robot": its file is as before them.
  EXPECT_EQ(keys, (std::vector<std::string>{"suite", "runs", "seed", "planners", "shard", "version",
                                            "checksum"}));
  const json uni = rewritten(s1_, [](BenchResult& b) { b.robot = RobotModel::kUnicycle; });
  keys.clear();
  for (const auto& [k, v] : uni.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"suite", "runs", "seed", "planners", "shard", "version",
                                            "robot", "checksum"}));
  EXPECT_EQ(j(s1_)["shard"], json({{"index", 1}, {"count", 2}}));
}

TEST_F(MergeTest, AnotherRobotIsAnotherSweep) {
  const json uni = rewritten(s1_, [](BenchResult& b) { b.robot = RobotModel::kUnicycle; });
  EXPECT_EQ(uni["robot"], "unicycle");
  EXPECT_EQ(merge(j(s0_), uni),
            "b.json: /robot: \"unicycle\" is another sweep (a.json has \"holonomic\")");
  json bad = j(s1_);
  bad["robot"] = "tank";
  EXPECT_EQ(merge({bad.dump()})
                .rfind("a.json: /robot: must be \"holonomic\" or \"unicycle\", not \"tank\"", 0),
            0u)
      << merge({bad.dump()});
}

TEST_F(MergeTest, OneShardAloneIsRefused) {
  EXPECT_EQ(merge({*s0_}),
            "a.json: /shard: shard 1/2 is missing (every shard of the sweep must be given)");
}

TEST_F(MergeTest, AShardTwiceIsRefused) {
  EXPECT_EQ(merge({*s0_, *s0_}), "b.json: /shard/index: shard 0/2 is given twice (also a.json)");
}

TEST_F(MergeTest, ShardsOfAnotherCountAreRefused) {
  EXPECT_EQ(merge({*s0_, *q1_}), "b.json: /shard/count: 4 shards, but a.json is shard 0/2");
}

TEST_F(MergeTest, AnEmptyPerRunIsRefused) {
  json b = j(s1_);
  b["planners"]["straight"]["rows"][0]["per_run"] = json::array();
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /planners/straight/rows/0/per_run: has 0 runs; shard 1/2 of 3 runs holds 1");
}

TEST_F(MergeTest, EditedStepsAreRefused) {
  json b = j(s0_);
  json& steps = b["planners"]["dwa"]["rows"][1]["per_run"][0]["steps"];
  const int real = steps.get<int>();
  steps = real + 7;  // the summary no longer fits
  std::string e = merge(j(s1_), b);
  EXPECT_EQ(e.rfind("b.json: /planners/dwa/rows/1/steps/", 0), 0u) << e;
  EXPECT_NE(e.find("does not match per_run, which gives"), std::string::npos) << e;
  steps = real - 7;  // nor do the run's own planning cycles (one per step)
  e = merge(j(s1_), b);
  EXPECT_EQ(e.rfind("b.json: /planners/dwa/rows/1/per_run/0/plan_ms: has ", 0), 0u) << e;
  b = j(s0_);
  b["planners"]["dwa"]["rows"][1]["steps"]["avg"] = 1.5;  // the summary alone
  EXPECT_EQ(merge(j(s1_), b).rfind(
                "b.json: /planners/dwa/rows/1/steps/avg: does not match per_run, which gives ", 0),
            0u);
}

TEST_F(MergeTest, EditedCollisionsAreRefused) {
  json b = j(s0_);
  b["planners"]["straight"]["rows"][0]["collisions"]["worst"] = 1000;
  const std::string e = merge(j(s1_), b);
  EXPECT_EQ(e.rfind("b.json: /planners/straight/rows/0/collisions/worst: does not match per_run, "
                    "which gives ",
                    0),
            0u)
      << e;
  b = j(s0_);
  b["planners"]["straight"]["rows"][0]["reached"] = 0;
  b["planners"]["straight"]["rows"][0]["per_run"][0]["collisions"] = 1000;
  EXPECT_NE(merge(j(s1_), b).find("does not match per_run"), std::string::npos);
}

TEST_F(MergeTest, RunIndicesOutOfTheShardAreRefused) {
  json b = j(s0_);
  b["planners"]["straight"]["rows"][0]["per_run"][1]["run"] = 99;
  EXPECT_EQ(
      merge(j(s1_), b),
      "b.json: /planners/straight/rows/0/per_run/1/run: must be an integer in [0, 2] (got 99)");
  b["planners"]["straight"]["rows"][0]["per_run"][1]["run"] = -3;
  EXPECT_EQ(
      merge(j(s1_), b),
      "b.json: /planners/straight/rows/0/per_run/1/run: must be an integer in [0, 2] (got -3)");
  b["planners"]["straight"]["rows"][0]["per_run"][1]["run"] = 1;  // shard 0/2 holds runs 0 and 2
  EXPECT_EQ(merge(j(s1_), b),
            "b.json: /planners/straight/rows/0/per_run/1/run: must be 2 (got 1): a shard holds its "
            "runs once each, in "
            "order");
}

TEST_F(MergeTest, ChangedRowMetadataIsRefused) {
  // Consistent within the file (every planner, table1's label and density), but another sweep.
  json b = rewritten(s1_, [](BenchResult& r) {
    for (auto& p : r.planners) {
      p.rows[1].label = "81";
      p.rows[1].obstacles = 81;
      p.rows[1].density = table1Density(81);
    }
  });
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /planners/straight/rows/1/label: \"81\" is another sweep (a.json has \"80\")");
  // One planner's row only.
  b = j(s1_);
  b["planners"]["dwa"]["rows"][1]["label"] = "81";
  b["planners"]["dwa"]["rows"][1]["obstacles"] = 81;
  b["planners"]["dwa"]["rows"][1]["density"] = table1Density(81);
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /planners/dwa/rows/1: is row \"81\" (81 obstacles), but "
            "/planners/straight/rows/1 is \"80\" (80 "
            "obstacles): every planner runs the same rows");
  // A density that is not table1's.
  b = j(s1_);
  b["planners"]["straight"]["rows"][0]["density"] = 0.5;
  EXPECT_EQ(merge(j(s0_), b).rfind("b.json: /planners/straight/rows/0/density: must be ", 0), 0u);
}

TEST(BenchSensing, TheNoisySweepNamesItsSensor) {
  std::vector<PlannerVariant> planners(1);
  ASSERT_EQ(parsePlannerVariant("straight", planners[0]), "");
  BenchOptions opt;
  opt.runs = 2;
  opt.sensing = SensingPreset::kNoisy;
  BenchResult out;
  ASSERT_EQ(runBench(table1Suite(5, {20}), planners, opt, out), "");
  EXPECT_EQ(out.sensing, "noisy");
  const std::string text = benchToJson(out);
  EXPECT_EQ(json::parse(text)["sensing"], "noisy");
  const LoadedBench back = benchFromJson(text, "n.json");
  ASSERT_EQ(back.error, "");
  EXPECT_EQ(back.bench.sensing, "noisy");
  BenchResult foggy = out;
  foggy.sensing = "foggy";  // written whole, so its checksum fits
  EXPECT_EQ(benchFromJson(benchToJson(foggy), "f.json").error,
            "f.json: /sensing: must be \"exact\", \"noisy\" or \"laser\", not \"foggy\"");
  // The preset: 0.05 of a step in table1, dropout 0.1, one cycle late, estimated.
  const Scenario s = table1Scenario(20, 5, 0);
  const SensingSpec sp = noisySensing(s, -1.0, 5);
  EXPECT_EQ(sp.position_noise, 0.05);
  EXPECT_EQ(sp.dropout, 0.1);
  EXPECT_EQ(sp.latency, 1);
  EXPECT_EQ(sp.velocity, VelocitySource::kEstimated);
  EXPECT_NE(sp.seed, noisySensing(s, -1.0, 6).seed);
  EXPECT_EQ(noisySensing(s, 0.07, 5).position_noise, 0.07);
}

TEST_F(MergeTest, AnotherSweepIsRefused) {
  json b = rewritten(s1_, [](BenchResult& r) { r.seed = 6; });
  EXPECT_EQ(merge(j(s0_), b), "b.json: /seed: 6 is another sweep (a.json has 5)");
  b = j(s1_);
  b["runs"] = 4;  // per_run no longer fits
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /planners/straight/rows/0/per_run: has 1 runs; shard 1/2 of 4 runs holds 2");
  b = rewritten(s1_, [](BenchResult& r) { r.version = "0.0.1"; });
  EXPECT_EQ(merge(j(s0_), b).rfind("b.json: /version: \"0.0.1\" is another gaplan", 0), 0u);
  b = rewritten(s1_, [](BenchResult& r) { r.planners[0].name = "straight:goal_weight=2"; });
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /planners: planners straight:goal_weight=2, dwa are another sweep (a.json has "
            "straight, dwa)");
  b["planners"] = {{"nosuch", j(s1_)["planners"]["straight"]}};
  EXPECT_EQ(merge(j(s0_), b), "b.json: /planners/nosuch: unknown planner \"nosuch\"");
  b = rewritten(s1_, [](BenchResult& r) { r.sensing = "noisy"; });
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /sensing: \"noisy\" is another sweep (a.json has \"exact\")");
  b = rewritten(s1_, [](BenchResult& r) { r.suite = "crowds"; });
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /suite: \"crowds\" is another sweep (a.json has \"table1\")");
  b = j(s1_);
  b["seed"] = 6;  // edited by hand: the checksum no longer fits
  EXPECT_EQ(merge(j(s0_), b).rfind("b.json: /checksum: fnv1a64:", 0), 0u);
}

// A number no summary repeats (a run's min_clearance), or a summary edited together with
// its per_run, is found only by the checksum; the same values re-spaced keep it.
TEST_F(MergeTest, TheChecksumFindsAnEditTheSummariesCannot) {
  json b = j(s1_);
  const std::string sum = b["checksum"].get<std::string>();
  ASSERT_EQ(sum.rfind("fnv1a64:", 0), 0u);
  ASSERT_EQ(sum.size(), 8u + 16u);
  b["planners"]["straight"]["rows"][0]["per_run"][0]["min_clearance"] = 1.5;
  const std::string e = merge(j(s0_), b);
  EXPECT_EQ(
      e.rfind("b.json: /checksum: " + sum + " does not match the file's contents (fnv1a64:", 0), 0u)
      << e;
  EXPECT_EQ(merge({*s0_, j(s1_).dump(2)}), "");  // indented: the same values, the same checksum
  b = j(s1_);
  b.erase("checksum");
  EXPECT_EQ(merge(j(s0_), b), "b.json: /checksum: missing");
}

TEST_F(MergeTest, DuplicateKeysAreRefused) {
  std::string t = *s1_;
  t.insert(1, "\"runs\":3,");
  EXPECT_EQ(merge({*s0_, t}), "b.json: /runs: duplicate key");
  t = *s1_;
  const auto at = t.find("\"per_run\":[{") + 12;
  t.insert(at, "\"steps\":1,");
  EXPECT_EQ(merge({*s0_, t}), "b.json: /planners/straight/rows/0/per_run/0/steps: duplicate key");
}

TEST_F(MergeTest, HugeNumbersAreRefusedNotWrapped) {
  json b = j(s1_);
  b["planners"]["straight"]["rows"][0]["per_run"][0]["steps"] = 1e300;
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /planners/straight/rows/0/per_run/0/steps: must be an integer in [0, "
            "10000000], not 1e+300");
  b = j(s1_);
  b["runs"] = std::uint64_t{1} << 40;
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /runs: must be an integer in [1, 1000000] (got 1099511627776)");
  b = j(s1_);
  b["planners"]["straight"]["rows"][0]["per_run"][0]["collisions"] = std::uint64_t{1} << 63;
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /planners/straight/rows/0/per_run/0/collisions: must be an integer in [0, "
            "2147483647] (got "
            "9223372036854775808)");
  b = j(s1_);
  b["seed"] = -1;
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /seed: must be an integer in [0, 18446744073709551615], not -1");
  b = j(s1_);
  b["shard"]["count"] = 3.0;
  EXPECT_EQ(merge(j(s0_), b), "b.json: /shard/count: must be an integer in [1, 1000000], not 3.0");
  b = j(s1_);
  b["shard"]["index"] = 2;
  EXPECT_EQ(merge(j(s0_), b), "b.json: /shard/index: must be an integer in [0, 1] (got 2)");
  b = j(s1_);
  b["planners"]["straight"]["rows"][0]["per_run"][0]["path_length"] = -1;
  EXPECT_EQ(merge(j(s0_), b),
            "b.json: /planners/straight/rows/0/per_run/0/path_length: must be >= 0 and <= 1e+300 "
            "(got -1)");
}

TEST_F(MergeTest, OtherShapesAreRefused) {
  json b = j(s1_);
  b.erase("shard");  // written by a gaplan before shards were recorded
  EXPECT_EQ(merge(j(s0_), b), "b.json: /shard: missing");
  b = j(s1_);
  b["planners"]["straight"]["rows"][0]["colour"] = 1;
  EXPECT_EQ(merge(j(s0_), b).rfind(
                "b.json: /planners/straight/rows/0/colour: unknown key (allowed here: ", 0),
            0u);
  b = j(s1_);
  b["planners"]["straight"]["rows"][0]["per_run"][0]["plan_ms"] = json::array({1, 2, 3, 4, 5});
  b["planners"]["straight"]["rows"][0]["per_run"][0]["steps"] = 2;
  EXPECT_EQ(merge(j(s0_), b).rfind(
                "b.json: /planners/straight/rows/0/per_run/0/plan_ms: has 5 planning cycles", 0),
            0u);
  EXPECT_EQ(merge({*s0_, "[1, 2"}).rfind("b.json: /: not valid JSON: ", 0), 0u);
  EXPECT_EQ(merge({*s0_, std::string(100, '[')}),
            "b.json: /0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0: nested deeper than 16 levels");
  // A newline in a key stays inside the one line.
  b = j(s1_);
  b["planners"]["straight"]["rows"][0]["per_run"][0]["x\nerror: y"] = 1;
  const std::string e = merge(j(s0_), b);
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_NE(e.find("x\\x0aerror: y"), std::string::npos) << e;
}

}  // namespace
}  // namespace gaplan
