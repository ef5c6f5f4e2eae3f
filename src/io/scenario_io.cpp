#include "gaplan/io/scenario_io.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <unordered_set>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "json_text.hpp"
#include "read_regular_file.hpp"

namespace gaplan {
namespace {

using json = nlohmann::json;

using io_detail::Bad;
using io_detail::fail;
using io_detail::typeName;

// One JSON value with its pointer, for messages that name where it is.
struct Node {
  const json& j;
  std::string ptr;

  Node at(std::string_view key) const { return {j.at(std::string(key)), ptr + "/" + std::string(key)}; }
  Node at(std::size_t i) const { return {j.at(i), ptr + "/" + std::to_string(i)}; }
  bool has(std::string_view key) const { return j.contains(std::string(key)); }

  void object(std::initializer_list<std::string_view> allowed) const {
    if (!j.is_object()) fail(ptr, "must be an object, not " + typeName(j));
    for (const auto& [k, v] : j.items()) {
      bool ok = false;
      for (auto a : allowed) ok = ok || k == a;
      if (!ok) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(ptr + "/" + k, fmt::format("unknown key (allowed here: {})", list));
      }
    }
  }
  double number(double lo, double hi, bool lo_open = false) const {
    if (!j.is_number()) fail(ptr, "must be a number, not " + typeName(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(ptr, "must be finite");
    if (v < lo || v > hi || (lo_open && v == lo))
      fail(ptr, fmt::format("must be {} {} and <= {} (got {})", lo_open ? ">" : ">=", lo, hi, v));
    return v;
  }
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const {
    if (!j.is_number_integer() && !(j.is_number_float() && std::floor(j.get<double>()) == j.get<double>()))
      fail(ptr, "must be an integer, not " + (j.is_number() ? std::string("a fraction") : typeName(j)));
    if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
      fail(ptr, fmt::format("must be in [{}, {}]", lo, hi));
    const double d = j.get<double>();
    if (!(d >= static_cast<double>(lo) && d <= static_cast<double>(hi)))
      fail(ptr, fmt::format("must be in [{}, {}]", lo, hi));
    return j.is_number_float() ? static_cast<std::int64_t>(d) : j.get<std::int64_t>();
  }
  std::string string() const {
    if (!j.is_string()) fail(ptr, "must be a string, not " + typeName(j));
    return j.get<std::string>();
  }
  Vec2 point(double limit) const {
    if (!j.is_array() || j.size() != 2) fail(ptr, "must be an array of two numbers [x, y]");
    return {at(0).number(-limit, limit), at(1).number(-limit, limit)};
  }
  const json& array(std::size_t max, const char* what) const {
    if (!j.is_array()) fail(ptr, "must be an array, not " + typeName(j));
    if (j.size() > max) fail(ptr, fmt::format("has {} {}, more than the limit {}", j.size(), what, max));
    return j;
  }
};

constexpr double L = ScenarioLimits::kMaxCoordinate;

Obstacle readObstacle(const Node& n, std::size_t rows_seen, std::size_t& track_points);

// SAX reader. It builds a DOM of everything but the obstacles, which it turns into
// Obstacle values one at a time as each one ends, so a file of 10^6 obstacles never
// holds 10^6 JSON objects (nlohmann's callback parser also rescans the parent array
// at every object end, which is quadratic). It limits nesting, refuses duplicate
// keys, and keeps the pointer of where it is so those errors can name it. An error
// in an obstacle is kept and raised by readScenario in the place the file order
// gives it, so every message is the one a whole-document reading gives.
class Reader {
 public:
  using string_t = json::string_t;

  json root;
  std::vector<Obstacle> obstacles;  // converted, in file order, up to the first bad one
  std::vector<std::uint8_t> id_given;
  std::size_t obstacle_count = 0;   // elements of /obstacles, stored or not
  std::optional<Bad> obstacle_error;
  std::size_t obstacle_error_index = 0;
  std::string syntax_error;  // nlohmann's what() when the text is not JSON

  bool null() { return value(json(nullptr)); }
  bool boolean(bool v) { return value(json(v)); }
  bool number_integer(json::number_integer_t v) { return value(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return value(json(v)); }
  bool number_float(json::number_float_t v, const string_t&) { return value(json(v)); }
  bool string(string_t& v) { return value(json(std::move(v))); }
  bool binary(json::binary_t& v) { return value(json(json::binary_t(std::move(v)))); }

  bool start_object(std::size_t) {
    checkDepth();
    json* node = put(json::object());
    frames_.push_back({node, false, Kind::kPlain, 0, {}, {}});
    return true;
  }
  bool start_array(std::size_t) {
    checkDepth();
    Kind kind = Kind::kPlain;
    const std::size_t d = frames_.size();
    if (d == 1 && !frames_[0].array && frames_[0].key == "obstacles") kind = Kind::kObstacles;
    if (d == 3 && frames_[1].kind == Kind::kObstacles && !frames_[2].array && frames_[2].key == "track" &&
        frames_[2].node != nullptr) {
      kind = Kind::kTrack;
      track_rows_ = 0;
    }
    json* node = put(json::array());
    frames_.push_back({node, true, kind, 0, {}, {}});
    return true;
  }
  bool key(string_t& k) {
    checkDepth();
    Frame& f = frames_.back();
    f.key = k;
    const bool dup = f.node ? f.node->contains(k) : !f.keys.insert(k).second;
    if (dup) fail(pointer(), "duplicate key");
    if (f.node) slot_ = &(*f.node)[k];
    return true;
  }
  bool end_object() { return end(); }
  bool end_array() { return end(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    syntax_error = e.what();
    return false;
  }

 private:
  enum class Kind { kPlain, kObstacles, kTrack };
  struct Frame {
    json* node;  // nullptr: not stored (an obstacle past a limit or an error)
    bool array;
    Kind kind;
    std::size_t index;
    std::string key;
    std::set<std::string> keys;  // duplicate check where there is no node
  };

  void checkDepth() const {
    if (frames_.size() > static_cast<std::size_t>(ScenarioLimits::kMaxDepth))
      fail(pointer(), fmt::format("nested deeper than {} levels", ScenarioLimits::kMaxDepth));
  }
  bool value(json&& v) {
    checkDepth();
    put(std::move(v));
    completed();
    return true;
  }
  bool end() {
    frames_.pop_back();
    completed();
    return true;
  }
  // A value has ended at the top frame: an obstacle is whole, or an index moves on.
  void completed() {
    if (frames_.empty()) return;
    if (frames_.back().kind == Kind::kObstacles) convertElement();
    if (frames_.back().array) ++frames_.back().index;
  }
  json* put(json&& v) {
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    Frame& f = frames_.back();
    if (f.kind == Kind::kObstacles) {
      ++obstacle_count;
      track_rows_ = 0;
      element_stored_ = obstacle_count <= ScenarioLimits::kMaxObstacles && !obstacle_error;
      if (!element_stored_) return nullptr;
      element_ = std::move(v);
      return &element_;
    }
    if (!f.node) return nullptr;
    if (f.kind == Kind::kTrack) {
      // Rows past the limit are counted, not kept: readObstacle refuses the track.
      if (++track_rows_ + track_points_ > ScenarioLimits::kMaxTrackPoints) return nullptr;
    }
    if (f.array) {
      auto& arr = f.node->get_ref<json::array_t&>();
      arr.push_back(std::move(v));
      return &arr.back();
    }
    *slot_ = std::move(v);
    return slot_;
  }
  void convertElement() {
    if (!element_stored_) return;
    const std::size_t i = frames_.back().index;
    try {
      const Node n{element_, "/obstacles/" + std::to_string(i)};
      obstacles.push_back(readObstacle(n, track_rows_, track_points_));
      id_given.push_back(n.has("id") ? 1 : 0);
    } catch (const Bad& b) {
      obstacle_error = b;
      obstacle_error_index = i;
    }
    element_ = json();
    element_stored_ = false;
  }
  std::string pointer() const {
    std::string p;
    for (const auto& f : frames_) p += "/" + (f.array ? std::to_string(f.index) : f.key);
    return p;
  }

  std::vector<Frame> frames_;
  json* slot_ = nullptr;  // where the value after a key goes
  json element_;          // the obstacle being read
  bool element_stored_ = false;
  std::size_t track_rows_ = 0;    // rows of the current obstacle's track, stored or not
  std::size_t track_points_ = 0;  // rows of the obstacles converted so far
};


// `rows_seen`: how many rows the track array has (the reader keeps only those within
// the limit). The wall check, which needs the world, is made by readScenario.
Obstacle readObstacle(const Node& n, std::size_t rows_seen, std::size_t& track_points) {
  n.object({"id", "radius", "position", "velocity", "track"});
  Obstacle o;
  if (n.has("id")) o.id = n.at("id").integer(std::numeric_limits<std::int64_t>::min() / 2,
                                              std::numeric_limits<std::int64_t>::max() / 2);
  if (!n.has("radius")) fail(n.ptr, "missing \"radius\"");
  o.radius = n.at("radius").number(0.0, L, true);
  const bool linear = n.has("position") || n.has("velocity");
  if (linear && n.has("track")) fail(n.ptr, "has both position/velocity and track; give one");
  if (!linear && !n.has("track")) fail(n.ptr, "needs position and velocity, or a track");
  if (linear) {
    if (!n.has("position")) fail(n.ptr, "missing \"position\" (velocity needs it)");
    if (!n.has("velocity")) fail(n.ptr, "missing \"velocity\" (position needs it)");
    o.position = n.at("position").point(L);
    o.velocity = n.at("velocity").point(ScenarioLimits::kMaxSpeed);
    if (norm(o.velocity) > ScenarioLimits::kMaxSpeed)
      fail(n.ptr + "/velocity", fmt::format("speed must be <= {}", ScenarioLimits::kMaxSpeed));
    return o;
  }
  const Node tr = n.at("track");
  if (!tr.j.is_array()) fail(tr.ptr, "must be an array, not " + typeName(tr.j));
  if (rows_seen > ScenarioLimits::kMaxTrackPoints)
    fail(tr.ptr, fmt::format("has {} points, more than the limit {}", rows_seen, ScenarioLimits::kMaxTrackPoints));
  const json& rows = tr.j;
  if (rows_seen == 0) fail(tr.ptr, "must have at least one [t, x, y] point");
  track_points += rows_seen;
  if (track_points > ScenarioLimits::kMaxTrackPoints)
    fail(tr.ptr, fmt::format("the scenario has more than {} track points", ScenarioLimits::kMaxTrackPoints));
  o.track.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Node row = tr.at(i);
    if (!row.j.is_array() || row.j.size() != 3) fail(row.ptr, "must be [t, x, y]");
    TrackPoint q{row.at(0).number(-L, L), {row.at(1).number(-L, L), row.at(2).number(-L, L)}};
    if (!o.track.empty() && !(q.t > o.track.back().t))
      fail(row.ptr + "/0", fmt::format("times must increase strictly ({} after {})", q.t, o.track.back().t));
    if (!o.track.empty() &&
        distance(q.p, o.track.back().p) / (q.t - o.track.back().t) > ScenarioLimits::kMaxSpeed)
      fail(row.ptr, fmt::format("moves faster than {} from the point before", ScenarioLimits::kMaxSpeed));
    o.track.push_back(q);
  }
  return o;
}

ParamValue readParam(const Node& n) {
  if (n.j.is_boolean()) return n.j.get<bool>();
  if (n.j.is_string()) return n.j.get<std::string>();
  if (n.j.is_number()) {
    const double v = n.j.get<double>();
    if (!std::isfinite(v)) fail(n.ptr, "must be finite");
    return v;
  }
  fail(n.ptr, "must be a number, a boolean or a string, not " + typeName(n.j));
}

Scenario readScenario(const json& root, Reader& rd) {
  const Node n{root, ""};
  n.object({"format", "name", "world", "time_step", "max_steps", "robot", "obstacles", "planner"});
  if (!n.has("format")) fail("/format", "missing; must be \"gaplan-scenario/1\"");
  if (n.at("format").string() != "gaplan-scenario/1")
    fail("/format", "must be \"gaplan-scenario/1\"");
  Scenario s;
  if (n.has("name")) s.name = n.at("name").string();
  if (!n.has("world")) fail("/world", "missing");
  {
    const Node w = n.at("world");
    w.object({"min", "max", "walls"});
    if (!w.has("min")) fail("/world/min", "missing");
    if (!w.has("max")) fail("/world/max", "missing");
    s.world.bounds.min = w.at("min").point(L);
    s.world.bounds.max = w.at("max").point(L);
    if (!(s.world.bounds.min.x < s.world.bounds.max.x) || !(s.world.bounds.min.y < s.world.bounds.max.y))
      fail("/world", "min must be below max on both axes");
    if (w.has("walls")) {
      const std::string walls = w.at("walls").string();
      if (walls == "bounce") s.world.walls = Walls::kBounce;
      else if (walls == "open") s.world.walls = Walls::kOpen;
      else fail("/world/walls", "must be \"bounce\" or \"open\"");
    }
  }
  if (n.has("time_step")) s.time_step = n.at("time_step").number(0.0, 1e6, true);
  if (n.has("max_steps")) s.max_steps = static_cast<int>(n.at("max_steps").integer(1, ScenarioLimits::kMaxSteps));
  if (!n.has("robot")) fail("/robot", "missing");
  {
    const Node r = n.at("robot");
    r.object({"start", "goal", "max_speed", "radius", "sensor_range", "goal_tolerance", "goal_knowledge"});
    if (!r.has("start")) fail("/robot/start", "missing");
    if (!r.has("goal")) fail("/robot/goal", "missing");
    s.robot.start = r.at("start").point(L);
    s.robot.goal = r.at("goal").point(L);
    if (!s.world.bounds.contains(s.robot.start)) fail("/robot/start", "must be inside the world");
    if (!s.world.bounds.contains(s.robot.goal)) fail("/robot/goal", "must be inside the world");
    if (r.has("max_speed")) s.robot.max_speed = r.at("max_speed").number(0.0, ScenarioLimits::kMaxSpeed, true);
    if (r.has("radius")) s.robot.radius = r.at("radius").number(0.0, L);
    if (r.has("sensor_range")) s.robot.sensor_range = r.at("sensor_range").number(0.0, L, true);
    if (r.has("goal_tolerance")) s.robot.goal_tolerance = r.at("goal_tolerance").number(0.0, L);
    if (r.has("goal_knowledge")) {
      const std::string k = r.at("goal_knowledge").string();
      if (k == "position") s.robot.goal_knowledge = GoalKnowledge::kPosition;
      else if (k == "bearing") s.robot.goal_knowledge = GoalKnowledge::kBearing;
      else if (k == "none") s.robot.goal_knowledge = GoalKnowledge::kNone;
      else fail("/robot/goal_knowledge", "must be \"position\", \"bearing\" or \"none\"");
    }
  }
  if (n.has("obstacles")) {
    const Node os = n.at("obstacles");
    if (!os.j.is_array()) fail(os.ptr, "must be an array, not " + typeName(os.j));
    if (rd.obstacle_count > ScenarioLimits::kMaxObstacles)
      fail(os.ptr, fmt::format("has {} obstacles, more than the limit {}", rd.obstacle_count,
                               ScenarioLimits::kMaxObstacles));
    std::unordered_set<std::int64_t> ids;
    for (std::size_t i = 0; i < rd.obstacle_count; ++i) {
      if (rd.obstacle_error && rd.obstacle_error_index == i) throw *rd.obstacle_error;
      const Obstacle& o = rd.obstacles[i];
      const std::string ptr = "/obstacles/" + std::to_string(i);
      if (!o.tracked() && s.world.walls == Walls::kBounce && !s.world.bounds.contains(o.position))
        fail(ptr + "/position", "must be inside the world when its walls bounce");
      if (rd.id_given[i] && !ids.insert(o.id).second) fail(ptr + "/id", fmt::format("duplicate id {}", o.id));
    }
    s.obstacles = std::move(rd.obstacles);
    // Obstacles without an id are numbered after the largest given one.
    std::int64_t next = 1;
    for (auto id : ids) next = std::max(next, id + 1);
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
      if (!rd.id_given[i]) s.obstacles[i].id = next++;
  }
  if (n.has("planner")) {
    const Node p = n.at("planner");
    p.object({"name", "seed", "params"});
    if (p.has("name")) s.planner.name = p.at("name").string();
    if (p.has("seed")) s.planner.seed = static_cast<std::uint64_t>(p.at("seed").integer(0, std::numeric_limits<std::int64_t>::max()));
    if (p.has("params")) {
      const Node ps = p.at("params");
      if (!ps.j.is_object()) fail(ps.ptr, "must be an object, not " + typeName(ps.j));
      for (const auto& [k, v] : ps.j.items()) s.planner.params.push_back({k, readParam(ps.at(k)), ps.at(k).ptr});
    }
  }
  if (auto e = validateScenario(s); !e.empty()) {
    const auto colon = e.find(": ");
    fail(e.substr(0, colon), e.substr(colon + 2));
  }
  return s;
}

}  // namespace

std::string validateScenario(const Scenario& s) {
  const double half_cells = s.robot.sensor_range / s.step();
  if (half_cells > ScenarioLimits::kMaxMapHalfCells)
    return fmt::format("/robot/sensor_range: sensor_range / (max_speed x time_step) is {:.0f}; at most {} "
                       "(the local map would be too large)", half_cells, ScenarioLimits::kMaxMapHalfCells);
  if (static_cast<double>(s.max_steps) * s.time_step > 1e12) return "/max_steps: max_steps x time_step is too large";
  return {};
}

LoadedScenario parseScenario(std::string_view text, std::string_view name) {
  LoadedScenario out;
  try {
    Reader rd;
    if (!json::sax_parse(text.begin(), text.end(), &rd, nlohmann::detail::input_format_t::json, true, false)) {
      out.error = fmt::format("{}: /: not valid JSON: {}", name, io_detail::jsonReason(rd.syntax_error));
      return out;
    }
    out.scenario = readScenario(rd.root, rd);
    // Parameters are checked when the planner is made; their messages name the file.
    for (auto& p : out.scenario->planner.params) p.origin = fmt::format("{}: {}", name, p.origin);
  } catch (const Bad& b) {
    out.error = fmt::format("{}: {}: {}", name, b.pointer, b.message);
  } catch (const json::exception& e) {
    // A parse error, or a number overflow and the like: also a malformed file.
    out.error = fmt::format("{}: /: not valid JSON: {}", name, io_detail::jsonReason(e.what()));
  } catch (const std::bad_alloc&) {
    out.error = fmt::format("{}: /: out of memory", name);
  }
  return out;
}

LoadedScenario loadScenario(const std::string& path) {
  LoadedScenario out;
  std::string text;
  if (auto e = io_detail::readRegularFile(path, ScenarioLimits::kMaxFileBytes, text); !e.empty()) {
    out.error = std::move(e);
    return out;
  }
  return parseScenario(text, path);
}

std::string scenarioToJson(const Scenario& s, int indent) {
  json j;
  j["format"] = "gaplan-scenario/1";
  if (!s.name.empty()) j["name"] = s.name;
  j["world"] = {{"min", {s.world.bounds.min.x, s.world.bounds.min.y}},
                {"max", {s.world.bounds.max.x, s.world.bounds.max.y}},
                {"walls", s.world.walls == Walls::kBounce ? "bounce" : "open"}};
  j["time_step"] = s.time_step;
  j["max_steps"] = s.max_steps;
  json r = {{"start", {s.robot.start.x, s.robot.start.y}},
            {"goal", {s.robot.goal.x, s.robot.goal.y}},
            {"max_speed", s.robot.max_speed},
            {"radius", s.robot.radius},
            {"sensor_range", s.robot.sensor_range},
            {"goal_tolerance", s.goalTolerance()}};
  if (s.robot.goal_knowledge != GoalKnowledge::kPosition)
    r["goal_knowledge"] = s.robot.goal_knowledge == GoalKnowledge::kBearing ? "bearing" : "none";
  j["robot"] = r;
  json os = json::array();
  for (const auto& o : s.obstacles) {
    json jo = {{"id", o.id}, {"radius", o.radius}};
    if (o.tracked()) {
      json tr = json::array();
      for (const auto& q : o.track) tr.push_back({q.t, q.p.x, q.p.y});
      jo["track"] = tr;
    } else {
      jo["position"] = {o.position.x, o.position.y};
      jo["velocity"] = {o.velocity.x, o.velocity.y};
    }
    os.push_back(jo);
  }
  j["obstacles"] = os;
  json params = json::object();
  for (const auto& p : s.planner.params)
    std::visit([&](const auto& v) { params[p.key] = v; }, p.value);
  j["planner"] = {{"name", s.planner.name}, {"seed", s.planner.seed}, {"params", params}};
  return j.dump(indent);
}

}  // namespace gaplan
