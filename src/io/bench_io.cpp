#include "gaplan/io/bench_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <streambuf>
#include <unordered_set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gaplan/io/scenario_io.hpp"
#include "gaplan/registry/registry.hpp"
#include "gaplan/suite/harness.hpp"
#include "gaplan/suite/table1.hpp"
#include "json_text.hpp"
#include "read_regular_file.hpp"

namespace gaplan {

using json = nlohmann::ordered_json;

namespace {

// ---------------------------------------------------------------- writing

json statJson(const Stat& s) {
  return {{"best", s.best}, {"worst", s.worst}, {"avg", s.avg}, {"std", s.std}};
}

json finiteOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// ---------------------------------------------------------------- the checksum

// FNV-1a (64 bits) of the bytes written to it: the JSON text is streamed through, so a
// 256 MiB file is never held twice. Not a signature: it catches a number edited by
// hand (or a summary and its per_run edited to agree), not a forger.
class Fnv1aBuf : public std::streambuf {
 public:
  std::uint64_t hash = 14695981039346656037ULL;

 protected:
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) add(static_cast<char>(c));
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i) add(s[i]);
    return n;
  }

 private:
  void add(char c) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
};

constexpr std::string_view kChecksumKey = "checksum";

// "fnv1a64:<16 hex digits>" of every key and value of the file but the checksum, in the
// file's order, each value as nlohmann writes it: what the writer wrote and what a reader
// re-reads agree whatever the spacing or the spelling of a number (1e2 and 100.0).
std::string checksumOf(const json& root) {
  Fnv1aBuf buf;
  std::ostream os(&buf);
  for (const auto& [k, v] : root.items()) {
    if (k == kChecksumKey) continue;
    os << k << '\0' << v << '\0';
  }
  os.flush();
  return fmt::format("fnv1a64:{:016x}", buf.hash);
}

// A row without its per_run records: what the reader recomputes to check a file.
json rowSummaryJson(const RowResult& r) {
  const Timing t = r.planMs();
  json row = {{"label", r.label},
              {"obstacles", r.obstacles},
              {"density", r.density},
              {"count", r.runs.size()},
              {"reached", r.reached()},
              {"steps", statJson(r.steps())},
              {"collisions", statJson(r.collisions())},
              {"path_length", statJson(r.pathLength())},
              {"plan_ms", {{"median", t.median}, {"p99", t.p99}}}};
  json conv = json::array();
  for (const auto& g : r.convergence()) conv.push_back({g.min, g.mean});
  row["convergence"] = conv;
  if (r.hasShortest()) row["shortest_steps"] = statJson(r.shortestSteps());
  return row;
}

// ---------------------------------------------------------------- messages

// One line whatever the input: control bytes become \xNN, long texts are cut.
std::string printable(std::string_view s, std::size_t max = 200) {
  std::string out;
  for (const char c : s) {
    if (out.size() >= max) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  return out;
}

// A key as a JSON pointer segment (RFC 6901: "~" is "~0", "/" is "~1").
std::string segment(std::string_view key) {
  std::string s;
  for (const char c : key) {
    if (c == '~')
      s += "~0";
    else if (c == '/')
      s += "~1";
    else
      s += c;
  }
  return printable(s, 120);
}

using io_detail::Bad;
using io_detail::fail;
std::string typeName(const json& j) { return io_detail::typeName(j, true); }

// ---------------------------------------------------------------- strict parsing

// SAX reader that builds the DOM, refusing duplicate keys, nesting deeper than
// kMaxDepth and more values than the budget, with the pointer of where it is.
class StrictReader {
 public:
  using string_t = json::string_t;

  explicit StrictReader(std::size_t& budget) : budget_(budget) {}

  json root;
  std::string syntax_error;

  bool null() { return value(json(nullptr)); }
  bool boolean(bool v) { return value(json(v)); }
  bool number_integer(json::number_integer_t v) { return value(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return value(json(v)); }
  bool number_float(json::number_float_t v, const string_t&) { return value(json(v)); }
  bool string(string_t& v) { return value(json(std::move(v))); }
  bool binary(json::binary_t&) { fail(pointer(), "binary values are not JSON"); }
  bool start_object(std::size_t) {
    frames_.push_back({put(json::object()), false, 0, {}, {}});
    return true;
  }
  bool start_array(std::size_t) {
    frames_.push_back({put(json::array()), true, 0, {}, {}});
    return true;
  }
  bool key(string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) fail(pointer(), "duplicate key");
    return true;
  }
  bool end_object() { return end(); }
  bool end_array() { return end(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    syntax_error = e.what();
    return false;
  }

 private:
  struct Frame {
    json* node;
    bool array;
    std::size_t index;
    std::string key;
    std::unordered_set<std::string> keys;
  };

  json* put(json&& v) {
    if (frames_.size() >= static_cast<std::size_t>(BenchLimits::kMaxDepth))
      fail(pointer(), fmt::format("nested deeper than {} levels", BenchLimits::kMaxDepth));
    if (budget_ == 0)
      fail(pointer(), fmt::format("more than {} JSON values in the files of this merge (the limit)",
                                  BenchLimits::kMaxValues));
    --budget_;
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    Frame& f = frames_.back();
    if (f.array) {
      auto& arr = f.node->get_ref<json::array_t&>();
      arr.push_back(std::move(v));
      return &arr.back();
    }
    json& slot = (*f.node)[f.key];
    slot = std::move(v);
    return &slot;
  }
  bool value(json&& v) {
    put(std::move(v));
    completed();
    return true;
  }
  bool end() {
    frames_.pop_back();
    completed();
    return true;
  }
  void completed() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string pointer() const {
    std::string p;
    for (const auto& f : frames_) {
      p += '/';
      p += f.array ? std::to_string(f.index) : segment(f.key);
    }
    return p;
  }

  std::size_t& budget_;
  std::vector<Frame> frames_;
};

// One JSON value with its pointer, for messages that name where it is.
struct Node {
  const json& j;
  std::string ptr;

  Node at(std::string_view key) const {
    const std::string k(key);
    if (!j.contains(k)) fail(ptr + "/" + segment(key), "missing");
    return {j.at(k), ptr + "/" + segment(key)};
  }
  Node at(std::size_t i) const { return {j.at(i), ptr + "/" + std::to_string(i)}; }

  // An object with exactly these keys, and any of the `optional` ones.
  void object(std::initializer_list<std::string_view> keys,
              std::initializer_list<std::string_view> optional = {}) const {
    if (!j.is_object()) fail(ptr, "must be an object, not " + typeName(j));
    for (const auto& [k, v] : j.items()) {
      if (std::find(keys.begin(), keys.end(), k) == keys.end() &&
          std::find(optional.begin(), optional.end(), k) == optional.end()) {
        std::string list;
        for (auto a : keys) list += (list.empty() ? "" : ", ") + std::string(a);
        for (auto a : optional) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(ptr + "/" + segment(k), fmt::format("unknown key (allowed here: {})", list));
      }
    }
    for (auto k : keys)
      if (!j.contains(std::string(k))) fail(ptr + "/" + segment(k), "missing");
  }
  const json& array() const {
    if (!j.is_array()) fail(ptr, "must be an array, not " + typeName(j));
    return j;
  }
  // An integer in [lo, hi], checked before any conversion (no float, no wrap).
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const {
    const auto range = [&] { return fmt::format("must be an integer in [{}, {}]", lo, hi); };
    if (j.is_number_unsigned()) {
      const std::uint64_t v = j.get<std::uint64_t>();
      if (v > static_cast<std::uint64_t>(hi) || static_cast<std::int64_t>(v) < lo)
        fail(ptr, fmt::format("{} (got {})", range(), v));
      return static_cast<std::int64_t>(v);
    }
    if (j.is_number_integer()) {
      const std::int64_t v = j.get<std::int64_t>();
      if (v < lo || v > hi) fail(ptr, fmt::format("{} (got {})", range(), v));
      return v;
    }
    fail(ptr, fmt::format("{}, not {}", range(),
                          j.is_number_float() ? printable(j.dump(), 40) : typeName(j)));
  }
  int int32(int lo, int hi) const { return static_cast<int>(integer(lo, hi)); }
  std::uint64_t uint64() const {
    if (j.is_number_unsigned()) return j.get<std::uint64_t>();
    if (j.is_number_integer() && j.get<std::int64_t>() >= 0)
      return static_cast<std::uint64_t>(j.get<std::int64_t>());
    fail(ptr, fmt::format("must be an integer in [0, {}], not {}",
                          std::numeric_limits<std::uint64_t>::max(),
                          j.is_number() ? printable(j.dump(), 40) : typeName(j)));
  }
  double number(double lo, double hi) const {
    if (!j.is_number()) fail(ptr, "must be a number, not " + typeName(j));
    const double v = j.get<double>();
    if (!(v >= lo && v <= hi))
      fail(ptr, fmt::format("must be >= {} and <= {} (got {})", lo, hi, v));
    return v;
  }
  bool boolean() const {
    if (!j.is_boolean()) fail(ptr, "must be true or false, not " + typeName(j));
    return j.get<bool>();
  }
  std::string string() const {
    if (!j.is_string()) fail(ptr, "must be a string, not " + typeName(j));
    return j.get<std::string>();
  }
};

constexpr double kBig =
    1e300;  // finite doubles only: JSON cannot hold inf, this refuses what overflows later

GenerationStats readGeneration(const Node& n) {
  if (!n.j.is_array() || n.j.size() != 2) fail(n.ptr, "must be [min, mean]");
  return {n.at(0).number(-kBig, kBig), n.at(1).number(-kBig, kBig)};
}

// The runs shard k of m holds: k, k + m, ... below runs.
std::size_t runsInShard(int runs, int k, int m) {
  return k >= runs ? 0 : static_cast<std::size_t>((runs - 1 - k) / m + 1);
}

RunRecord readRun(const Node& n, int runs, int expected_run) {
  // Runs of a static world also have the shortest path (both keys or neither).
  const bool shortest =
      n.j.is_object() && (n.j.contains("shortest_steps") || n.j.contains("shortest_length"));
  if (shortest)
    n.object({"run", "reached", "steps", "collisions", "collision_steps", "path_length",
              "min_clearance", "convergence", "plan_ms", "searches", "shortest_length",
              "shortest_steps"});
  else
    n.object({"run", "reached", "steps", "collisions", "collision_steps", "path_length",
              "min_clearance", "convergence", "plan_ms", "searches"});
  RunRecord rr;
  rr.run = n.at("run").int32(0, runs - 1);
  if (rr.run != expected_run)
    fail(n.ptr + "/run",
         fmt::format("must be {} (got {}): a shard holds its runs once each, in order",
                     expected_run, rr.run));
  rr.reached = n.at("reached").boolean();
  rr.steps = n.at("steps").int32(0, ScenarioLimits::kMaxSteps);
  rr.collisions = n.at("collisions").int32(0, std::numeric_limits<int>::max());
  rr.collision_steps = n.at("collision_steps").int32(0, rr.steps);
  rr.path_length = n.at("path_length").number(0.0, kBig);
  const Node mc = n.at("min_clearance");
  rr.min_clearance =
      mc.j.is_null() ? std::numeric_limits<double>::infinity() : mc.number(-kBig, kBig);
  const Node conv = n.at("convergence");
  conv.array();
  rr.convergence.reserve(conv.j.size());
  for (std::size_t g = 0; g < conv.j.size(); ++g)
    rr.convergence.push_back(readGeneration(conv.at(g)));
  const Node ms = n.at("plan_ms");
  ms.array();
  if (ms.j.size() > static_cast<std::size_t>(rr.steps))
    fail(ms.ptr, fmt::format("has {} planning cycles, more than the run's {} steps", ms.j.size(),
                             rr.steps));
  rr.plan_ms.reserve(ms.j.size());
  for (std::size_t c = 0; c < ms.j.size(); ++c) rr.plan_ms.push_back(ms.at(c).number(0.0, kBig));
  if (shortest) {
    rr.shortest_length = n.at("shortest_length").number(0.0, kBig);
    rr.shortest_steps = n.at("shortest_steps").int32(0, std::numeric_limits<int>::max());
  }
  const Node se = n.at("searches");  // null: a planner that plans every cycle
  rr.searches = se.j.is_null() ? -1 : se.int32(0, static_cast<int>(rr.plan_ms.size()));
  return rr;
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

// The first place where `got` (from the file) differs from `want` (recomputed), or nothing.
std::optional<std::string> difference(const json& want, const json& got, const std::string& ptr) {
  if (want.is_number() && got.is_number()) {
    if (want.is_number_float() || got.is_number_float()) {
      if (close(want.get<double>(), got.get<double>())) return std::nullopt;
    } else if (want == got) {
      return std::nullopt;
    }
    return ptr;
  }
  if (want.type() != got.type()) return ptr;
  if (want.is_array()) {
    if (want.size() != got.size()) return ptr;
    for (std::size_t i = 0; i < want.size(); ++i)
      if (auto d = difference(want[i], got[i], ptr + "/" + std::to_string(i))) return d;
    return std::nullopt;
  }
  if (want.is_object()) {
    for (const auto& [k, v] : got.items())
      if (!want.contains(k)) return ptr + "/" + segment(k);
    for (const auto& [k, v] : want.items()) {
      if (!got.contains(k)) return ptr + "/" + segment(k);
      if (auto d = difference(v, got.at(k), ptr + "/" + segment(k))) return d;
    }
    return std::nullopt;
  }
  return want == got ? std::nullopt : std::optional<std::string>(ptr);
}

const json& atPointer(const json& root, const std::string& base, const std::string& ptr) {
  // ptr = base + "/a/b/0": walk the part after base (segments are plain keys or indices here).
  const json* j = &root;
  std::size_t pos = base.size();
  while (pos < ptr.size()) {
    const std::size_t next = ptr.find('/', pos + 1);
    const std::string seg =
        ptr.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1);
    if (j->is_array())
      j = &(*j)[static_cast<std::size_t>(std::stoul(seg))];
    else if (j->is_object() && j->contains(seg))
      j = &(*j)[seg];
    else
      return *j;
    pos = next == std::string::npos ? ptr.size() : next;
  }
  return *j;
}

RowResult readRow(const Node& n, const BenchResult& b) {
  if (n.j.is_object() && n.j.contains("shortest_steps"))  // static suites
    n.object({"label", "obstacles", "density", "count", "reached", "steps", "collisions",
              "path_length", "plan_ms", "convergence", "per_run", "shortest_steps"});
  else
    n.object({"label", "obstacles", "density", "count", "reached", "steps", "collisions",
              "path_length", "plan_ms", "convergence", "per_run"});
  RowResult r;
  r.label = n.at("label").string();
  r.obstacles = n.at("obstacles").int32(0, BenchLimits::kMaxObstacles);
  r.density = n.at("density").number(0.0, kBig);
  if (b.suite == "table1") {
    if (r.label != std::to_string(r.obstacles))
      fail(n.ptr + "/label",
           fmt::format("must be \"{}\" (table1 rows are named by their obstacles), not \"{}\"",
                       r.obstacles, printable(r.label, 60)));
    if (!close(r.density, table1Density(r.obstacles)))
      fail(n.ptr + "/density", fmt::format("must be {} for {} obstacles (got {})",
                                           table1Density(r.obstacles), r.obstacles, r.density));
  }
  const Node pr = n.at("per_run");
  pr.array();
  const std::size_t want = runsInShard(b.runs, b.shard_index, b.shard_count);
  if (pr.j.size() != want)
    fail(pr.ptr, fmt::format("has {} runs; shard {}/{} of {} runs holds {}", pr.j.size(),
                             b.shard_index, b.shard_count, b.runs, want));
  r.runs.reserve(want);
  for (std::size_t i = 0; i < want; ++i)
    r.runs.push_back(
        readRun(pr.at(i), b.runs, b.shard_index + static_cast<int>(i) * b.shard_count));
  // The summaries must be what per_run gives (an edited step count or collision shows here).
  const json recomputed =
      json::parse(rowSummaryJson(r).dump());  // non-finite numbers as the writer writes them
  for (const auto& [k, v] : recomputed.items()) {
    if (k == "label" || k == "obstacles" || k == "density") continue;
    if (auto d = difference(v, n.j.at(k), n.ptr + "/" + k))
      fail(*d, fmt::format("does not match per_run, which gives {}",
                           printable(atPointer(recomputed, n.ptr, *d).dump(), 80)));
  }
  return r;
}

// Every planner of a sweep runs the same rows: pr's (at `ptr`) must be first's.
void checkSameRows(const PlannerResult& pr, const PlannerResult& first, const std::string& ptr) {
  const std::string where = "/planners/" + segment(first.name) + "/rows";
  if (pr.rows.size() != first.rows.size())
    fail(ptr, fmt::format("has {} rows, but {} has {}", pr.rows.size(), where, first.rows.size()));
  for (std::size_t i = 0; i < pr.rows.size(); ++i) {
    const RowResult &a = pr.rows[i], &f = first.rows[i];
    if (a.label != f.label || a.obstacles != f.obstacles || a.density != f.density)
      fail(ptr + "/" + std::to_string(i),
           fmt::format("is row \"{}\" ({} obstacles), but {}/{} is \"{}\" ({} obstacles): "
                       "every planner runs "
                       "the same rows",
                       printable(a.label, 60), a.obstacles, where, i, printable(f.label, 60),
                       f.obstacles));
  }
}

void readBench(const json& root, BenchResult& b) {
  const Node n{root, ""};
  // "sensing" and "robot" are optional: files from before bench --sensing and --robot
  // have none (exact, holonomic: as they ran).
  n.object({"suite", "runs", "seed", "planners", "shard", "version", "checksum"},
           {"sensing", "robot"});
  b.suite = n.at("suite").string();
  if (b.suite != "table1" && b.suite != "crowds" && b.suite != "clutter" &&
      b.suite != "clutter-dynamic" && b.suite != "rooms")
    fail("/suite",
         fmt::format(
             "must be \"table1\", \"crowds\", \"clutter\", \"clutter-dynamic\" or \"rooms\", "
             "not \"{}\"",
             printable(b.suite, 60)));
  b.runs = n.at("runs").int32(1, BenchLimits::kMaxRuns);
  b.seed = n.at("seed").uint64();
  const Node sh = n.at("shard");
  sh.object({"index", "count"});
  b.shard_count = sh.at("count").int32(1, BenchLimits::kMaxRuns);
  b.shard_index = sh.at("index").int32(0, b.shard_count - 1);
  b.version = n.at("version").string();
  b.sensing = "exact";
  if (n.j.contains("sensing")) {
    b.sensing = n.at("sensing").string();
    if (b.sensing != "exact" && b.sensing != "noisy" && b.sensing != "laser")
      fail("/sensing", fmt::format("must be \"exact\", \"noisy\" or \"laser\", not \"{}\"",
                                   printable(b.sensing, 60)));
  }
  if (n.j.contains("robot")) {
    const std::string robot = n.at("robot").string();
    if (robot == "holonomic")
      b.robot = RobotModel::kHolonomic;
    else if (robot == "unicycle")
      b.robot = RobotModel::kUnicycle;
    else
      fail("/robot",
           fmt::format("must be \"holonomic\" or \"unicycle\", not \"{}\"", printable(robot, 60)));
  }
  const Node ps = n.at("planners");
  if (!ps.j.is_object()) fail(ps.ptr, "must be an object, not " + typeName(ps.j));
  if (ps.j.empty()) fail(ps.ptr, "has no planner");
  const auto& known = plannerNames();
  for (const auto& [label, pj] : ps.j.items()) {
    const Node p{pj, "/planners/" + segment(label)};
    PlannerVariant v;
    if (auto e = parsePlannerVariant(label, v); !e.empty()) fail(p.ptr, printable(e));
    if (std::find(known.begin(), known.end(), v.name) == known.end())
      fail(p.ptr, fmt::format("unknown planner \"{}\"", printable(v.name, 60)));
    p.object({"rows"});
    const Node rows = p.at("rows");
    rows.array();
    PlannerResult pr;
    pr.name = label;
    for (std::size_t i = 0; i < rows.j.size(); ++i) pr.rows.push_back(readRow(rows.at(i), b));
    // Every planner of a sweep runs the same rows.
    if (!b.planners.empty()) checkSameRows(pr, b.planners.front(), rows.ptr);
    b.planners.push_back(std::move(pr));
  }
  // Last, so that a summary that disagrees with per_run is named as such first.
  const std::string sum = n.at(kChecksumKey).string();
  if (sum != checksumOf(root))
    fail("/checksum",
         fmt::format("{} does not match the file's contents ({}): a number was changed after "
                     "gaplan wrote it; run the shard again",
                     printable(sum, 40), checksumOf(root)));
}

LoadedBench parseBench(std::string_view text, std::string_view name, std::size_t& budget) {
  LoadedBench out;
  const std::string file = printable(name, 4096);
  const auto nlohmannText = [](const std::string& what) {
    return printable(io_detail::jsonReason(what));
  };
  try {
    StrictReader rd(budget);
    if (!json::sax_parse(text.begin(), text.end(), &rd, nlohmann::detail::input_format_t::json,
                         true, false)) {
      out.error = fmt::format("{}: /: not valid JSON: {}", file, nlohmannText(rd.syntax_error));
      return out;
    }
    readBench(rd.root, out.bench);
  } catch (const Bad& b) {
    out.error = fmt::format("{}: {}: {}", file, b.pointer, b.message);
  } catch (const json::exception& e) {
    out.error = fmt::format("{}: /: not valid JSON: {}", file, nlohmannText(e.what()));
  } catch (const std::bad_alloc&) {
    out.error = fmt::format("{}: /: out of memory", file);
  }
  if (!out.error.empty()) out.bench = {};
  return out;
}

LoadedBench loadBenchWithin(const std::string& path, std::size_t& budget) {
  std::string text;
  if (auto e = io_detail::readRegularFile(path, BenchLimits::kMaxFileBytes, text); !e.empty()) {
    LoadedBench out;
    out.error = printable(e, 4400);
    return out;
  }
  return parseBench(text, path, budget);
}

}  // namespace

std::string benchToJson(const BenchResult& b, bool with_runs) {
  json j;
  j["suite"] = b.suite;
  j["runs"] = b.runs;
  j["seed"] = b.seed;
  json planners = json::object();
  for (const auto& p : b.planners) {
    json rows = json::array();
    for (const auto& r : p.rows) {
      json row = rowSummaryJson(r);
      if (with_runs) {
        json runs = json::array();
        for (const auto& rr : r.runs) {
          json c = json::array();
          for (const auto& g : rr.convergence) c.push_back({g.min, g.mean});
          json run = {{"run", rr.run},
                      {"reached", rr.reached},
                      {"steps", rr.steps},
                      {"collisions", rr.collisions},
                      {"collision_steps", rr.collision_steps},
                      {"path_length", rr.path_length},
                      {"min_clearance", finiteOrNull(rr.min_clearance)},
                      {"convergence", c},
                      {"plan_ms", rr.plan_ms},
                      {"searches", rr.searches >= 0 ? json(rr.searches) : json(nullptr)}};
          if (rr.shortest_steps >= 0) {
            run["shortest_length"] = rr.shortest_length;
            run["shortest_steps"] = rr.shortest_steps;
          }
          runs.push_back(run);
        }
        row["per_run"] = runs;
      }
      rows.push_back(row);
    }
    planners[p.name] = {{"rows", rows}};
  }
  j["planners"] = planners;
  // After the older keys, so that those read as before.
  j["shard"] = {{"index", b.shard_index}, {"count", b.shard_count}};
  j["version"] = b.version;
  // Only when not the default, so that an exact holonomic sweep's file is as before.
  if (b.sensing != "exact") j["sensing"] = b.sensing;
  if (b.robot == RobotModel::kUnicycle) j["robot"] = "unicycle";
  j[std::string(kChecksumKey)] = checksumOf(j);
  return j.dump();
}

LoadedBench benchFromJson(std::string_view text, std::string_view name) {
  std::size_t budget = BenchLimits::kMaxValues;
  return parseBench(text, name, budget);
}

LoadedBench loadBench(const std::string& path) {
  std::size_t budget = BenchLimits::kMaxValues;
  return loadBenchWithin(path, budget);
}

namespace {

// mergeBench's checks of part b against the first part, ref (`at` names b, `of` opens
// the note of what ref has): the same suite, seed, sensing, runs, version and robot.
std::string sameSweep(const BenchResult& b, const BenchResult& ref, const std::string& at,
                      const std::string& of) {
  if (b.suite != ref.suite)
    return fmt::format("{}/suite: \"{}\" is another sweep{}\"{}\")", at, printable(b.suite, 60), of,
                       printable(ref.suite, 60));
  if (b.seed != ref.seed)
    return fmt::format("{}/seed: {} is another sweep{}{})", at, b.seed, of, ref.seed);
  if (b.sensing != ref.sensing)
    return fmt::format("{}/sensing: \"{}\" is another sweep{}\"{}\")", at, printable(b.sensing, 60),
                       of, printable(ref.sensing, 60));
  if (b.runs != ref.runs)
    return fmt::format("{}/runs: {} is another sweep{}{})", at, b.runs, of, ref.runs);
  if (b.version != ref.version)
    return fmt::format(
        "{}/version: \"{}\" is another gaplan, whose planner defaults may differ{}\"{}\")", at,
        printable(b.version, 60), of, printable(ref.version, 60));
  if (b.robot != ref.robot)
    return fmt::format("{}/robot: \"{}\" is another sweep{}\"{}\")", at,
                       b.robot == RobotModel::kUnicycle ? "unicycle" : "holonomic", of,
                       ref.robot == RobotModel::kUnicycle ? "unicycle" : "holonomic");
  return {};
}

// The same planners (labels, in order) and, for each, the same rows.
std::string samePlannersAndRows(const BenchResult& b, const BenchResult& ref, const std::string& at,
                                const std::string& of) {
  std::string labels, ref_labels;
  for (const auto& p : b.planners) labels += (labels.empty() ? "" : ", ") + p.name;
  for (const auto& p : ref.planners) ref_labels += (ref_labels.empty() ? "" : ", ") + p.name;
  if (labels != ref_labels || b.planners.size() != ref.planners.size())
    return fmt::format("{}/planners: planners {} are another sweep{}{})", at, printable(labels), of,
                       printable(ref_labels));
  for (std::size_t p = 0; p < b.planners.size(); ++p) {
    const auto& rows = b.planners[p].rows;
    const auto& ref_rows = ref.planners[p].rows;
    const std::string where = at + "/planners/" + segment(b.planners[p].name) + "/rows";
    if (rows.size() != ref_rows.size())
      return fmt::format("{}: {} rows is another sweep{}{})", where, rows.size(), of,
                         ref_rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const RowResult &a = rows[r], &f = ref_rows[r];
      if (a.label != f.label)
        return fmt::format("{}/{}/label: \"{}\" is another sweep{}\"{}\")", where, r,
                           printable(a.label, 60), of, printable(f.label, 60));
      if (a.obstacles != f.obstacles)
        return fmt::format("{}/{}/obstacles: {} is another sweep{}{})", where, r, a.obstacles, of,
                           f.obstacles);
      if (a.density != f.density)
        return fmt::format("{}/{}/density: {} is another sweep{}{})", where, r, a.density, of,
                           f.density);
    }
  }
  return {};
}

// The first part with every other part's runs, each row's runs sorted by run: "" when
// every run is there exactly once, else what is wrong (named after the first part).
std::string joinRuns(const std::vector<BenchResult>& parts, const std::string& name0,
                     BenchResult& out) {
  out = parts.front();
  out.shard_index = 0;
  out.shard_count = 1;
  for (std::size_t k = 1; k < parts.size(); ++k)
    for (std::size_t p = 0; p < out.planners.size(); ++p)
      for (std::size_t r = 0; r < out.planners[p].rows.size(); ++r) {
        auto& dst = out.planners[p].rows[r].runs;
        const auto& src = parts[k].planners[p].rows[r].runs;
        dst.insert(dst.end(), src.begin(), src.end());
      }
  for (auto& p : out.planners) {
    for (auto& r : p.rows) {
      std::sort(r.runs.begin(), r.runs.end(),
                [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
      // Each shard was checked to hold exactly its runs, so this holds; kept as a guard.
      for (std::size_t i = 0; i < r.runs.size(); ++i)
        if (r.runs[i].run != static_cast<int>(i))
          return fmt::format("{}: /planners/{}/rows: run {} is not exactly once in the shards",
                             name0, segment(p.name), i);
      if (r.runs.size() != static_cast<std::size_t>(out.runs))
        return fmt::format("{}: /planners/{}/rows: the shards hold {} runs, not {}", name0,
                           segment(p.name), r.runs.size(), out.runs);
    }
  }
  return {};
}

}  // namespace

std::string mergeBench(const std::vector<BenchResult>& parts, const std::vector<std::string>& names,
                       BenchResult& out) {
  out = {};
  if (parts.empty()) return "nothing to merge";
  const auto name = [&](std::size_t k) {
    return printable(k < names.size() ? names[k] : fmt::format("part {}", k + 1), 4096);
  };
  const BenchResult& ref = parts.front();
  if (ref.shard_count < 1 || ref.shard_count > BenchLimits::kMaxRuns)
    return fmt::format("{}: /shard/count: must be in [1, {}]", name(0), BenchLimits::kMaxRuns);
  std::vector<int> shard_part(static_cast<std::size_t>(ref.shard_count),
                              -1);  // part holding shard k
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const BenchResult& b = parts[k];
    const std::string at = name(k) + ": ";
    const std::string of = " (" + name(0) + " has ";
    if (auto e = sameSweep(b, ref, at, of); !e.empty()) return e;
    if (b.shard_count != ref.shard_count)
      return fmt::format("{}/shard/count: {} shards, but {} is shard {}/{}", at, b.shard_count,
                         name(0), ref.shard_index, ref.shard_count);
    if (b.shard_index < 0 || b.shard_index >= b.shard_count)
      return fmt::format("{}/shard/index: must be in [0, {}]", at, b.shard_count - 1);
    int& holder = shard_part[static_cast<std::size_t>(b.shard_index)];
    if (holder >= 0)
      return fmt::format("{}/shard/index: shard {}/{} is given twice (also {})", at, b.shard_index,
                         b.shard_count, name(static_cast<std::size_t>(holder)));
    holder = static_cast<int>(k);
    if (auto e = samePlannersAndRows(b, ref, at, of); !e.empty()) return e;
  }
  for (std::size_t s = 0; s < shard_part.size(); ++s)
    if (shard_part[s] < 0)
      return fmt::format(
          "{}: /shard: shard {}/{} is missing (every shard of the sweep must be given)", name(0), s,
          ref.shard_count);
  return joinRuns(parts, name(0), out);
}

LoadedBench mergeBenchFiles(const std::vector<std::string>& paths) {
  LoadedBench out;
  std::vector<BenchResult> parts;
  std::size_t budget = BenchLimits::kMaxValues;  // over all files
  for (const auto& f : paths) {
    LoadedBench l = loadBenchWithin(f, budget);
    if (!l.error.empty()) {
      out.error = std::move(l.error);
      return out;
    }
    parts.push_back(std::move(l.bench));
  }
  out.error = mergeBench(parts, paths, out.bench);
  return out;
}

}  // namespace gaplan
