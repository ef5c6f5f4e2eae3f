#include "gaplan/io/scenario_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "gaplan/io/map_io.hpp"
#include "json_text.hpp"
#include "read_regular_file.hpp"

namespace gaplan {
namespace {

using json = nlohmann::json;
using Keys = std::span<const std::string_view>;

using io_detail::Bad;
using io_detail::fail;
using io_detail::typeName;

// The robot's heading (rad) and rates (rad/s, units/s^2, rad/s^2) a file may give.
constexpr double kMaxHeading = 1e3;
constexpr double kMaxRate = 1e9;
// A laser's field of view may exceed 2 pi by this much (rad) and is then the full circle.
constexpr double kFovSlack = 1e-4;

// The keys each object of the format may hold: the reader stores only these, and
// readScenario refuses any other.
constexpr std::array<std::string_view, 11> kRootKeys{
    "format",    "name",    "world",      "time_step",       "max_steps", "robot",
    "obstacles", "planner", "static_map", "static_polygons", "sensing"};
constexpr std::array<std::string_view, 10> kSensingKeys{
    "model", "position_noise", "dropout",     "latency",   "velocity",
    "seed",  "beams",          "range_noise", "max_range", "fov"};
// The keys of each sensing model ("seed" and "model" are both's).
constexpr std::array<std::string_view, 4> kDetectionKeys{"position_noise", "dropout", "latency",
                                                         "velocity"};
constexpr std::array<std::string_view, 4> kLaserKeys{"beams", "range_noise", "max_range", "fov"};
constexpr std::array<std::string_view, 3> kWorldKeys{"min", "max", "walls"};
constexpr std::array<std::string_view, 12> kRobotKeys{"start",          "goal",
                                                      "max_speed",      "radius",
                                                      "sensor_range",   "goal_tolerance",
                                                      "goal_knowledge", "model",
                                                      "heading",        "max_angular_speed",
                                                      "max_accel",      "max_angular_accel"};
constexpr std::array<std::string_view, 3> kPlannerKeys{"name", "seed", "params"};
constexpr std::array<std::string_view, 5> kObstacleKeys{"id", "radius", "position", "velocity",
                                                        "track"};

bool among(std::string_view k, Keys allowed) {
  return std::find(allowed.begin(), allowed.end(), k) != allowed.end();
}

// One JSON value with its pointer, for messages that name where it is.
struct Node {
  const json& j;
  std::string ptr;

  Node at(std::string_view key) const {
    return {j.at(std::string(key)), ptr + "/" + std::string(key)};
  }
  Node at(std::size_t i) const { return {j.at(i), ptr + "/" + std::to_string(i)}; }
  bool has(std::string_view key) const { return j.contains(std::string(key)); }

  void object(Keys allowed) const {
    if (!j.is_object()) fail(ptr, "must be an object, not " + typeName(j));
    for (const auto& [k, v] : j.items()) {
      if (among(k, allowed)) continue;
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(ptr + "/" + k, fmt::format("unknown key (allowed here: {})", list));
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
  // An integer written as one (7) or as a whole double (7.0). The range is checked
  // on the int64 value; a double is first checked against [-2^63, 2^63) in double
  // (both bounds exact), so its conversion is always defined.
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const {
    const auto outside = [&] { fail(ptr, fmt::format("must be in [{}, {}]", lo, hi)); };
    std::int64_t v = 0;
    if (j.is_number_unsigned()) {
      const auto u = j.get<std::uint64_t>();
      if (hi < 0 || u > static_cast<std::uint64_t>(hi)) outside();
      v = static_cast<std::int64_t>(u);
    } else if (j.is_number_integer()) {
      v = j.get<std::int64_t>();
    } else if (j.is_number_float()) {
      const double d = j.get<double>();
      if (std::floor(d) != d) fail(ptr, "must be an integer, not a fraction");
      if (!(d >= -0x1p63 && d < 0x1p63)) outside();
      v = static_cast<std::int64_t>(d);
    } else {
      fail(ptr, "must be an integer, not " + typeName(j));
    }
    if (v < lo || v > hi) outside();
    return v;
  }
  std::string string() const {
    if (!j.is_string()) fail(ptr, "must be a string, not " + typeName(j));
    return j.get<std::string>();
  }
  Vec2 point(double limit) const {
    if (!j.is_array() || j.size() != 2) fail(ptr, "must be an array of two numbers [x, y]");
    return {at(0).number(-limit, limit), at(1).number(-limit, limit)};
  }
};

constexpr double L = ScenarioLimits::kMaxCoordinate;

// One obstacle's track as the reader streamed it: the rows kept (within the limits,
// up to the first bad one), how many the file has, and the first bad row.
struct TrackRead {
  std::vector<TrackPoint> points;
  std::size_t rows = 0;
  std::optional<Bad> error;
};

Obstacle readObstacle(const Node& n, TrackRead& track, std::size_t& track_points);

// Watches the text as the JSON lexer reads it and ends the input early where the
// lexer would gather more than ScenarioLimits::kMaxTokenBytes: nlohmann's lexer
// keeps a whole string or number before the reader sees it, and also keeps every
// byte from the start of the last key or value up to the next (brackets, commas,
// white space), so one 1 GiB string, number or run of `[],` would take 1.5 to 3 GB
// more. Quotes are matched as JSON does (a backslash escapes the next byte); where
// the text is not JSON the parser has already stopped.
struct TextGuard {
  enum class Trip { kNone, kString, kNumber, kGap };
  bool in_string = false;
  bool escape = false;
  bool in_word = false;   // a number or a literal
  std::size_t token = 0;  // bytes of the current string, number or literal
  std::size_t gap = 0;    // bytes outside any since the last one began
  Trip tripped = Trip::kNone;

  void pass(char c) {
    constexpr std::size_t kMax = ScenarioLimits::kMaxTokenBytes;
    if (in_string) {
      if (escape)
        escape = false;
      else if (c == '\\')
        escape = true;
      else if (c == '"')
        in_string = false;
      if (++token > kMax) tripped = Trip::kString;
    } else if (c == '"') {
      in_string = true, in_word = false, token = 1, gap = 0;
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '[' || c == ']' ||
               c == '{' || c == '}' || c == ':' || c == ',') {
      in_word = false;
      if (++gap > kMax) tripped = Trip::kGap;
    } else {
      if (!in_word) in_word = true, token = 0, gap = 0;
      if (++token > kMax) tripped = Trip::kNumber;
    }
  }
};

class GuardedText {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  GuardedText(const char* p, TextGuard* g) : p_(p), g_(g) {}
  reference operator*() const { return *p_; }
  GuardedText& operator++() {
    g_->pass(*p_);
    ++p_;
    return *this;
  }
  GuardedText operator++(int) {
    GuardedText t = *this;
    ++*this;
    return t;
  }
  // A tripped guard makes the text end here.
  bool operator==(const GuardedText& o) const {
    return p_ == o.p_ || g_->tripped != TextGuard::Trip::kNone;
  }
  bool operator!=(const GuardedText& o) const { return !(*this == o); }

 private:
  const char* p_;
  TextGuard* g_;
};

// SAX reader. It keeps a small JSON tree of only what readScenario looks at, and
// turns each obstacle into an Obstacle as it ends and each track row into a
// TrackPoint as it ends, so what a file makes it allocate is bounded by the limits,
// not by the file's size:
// - every position has a shape (the format's schema); a value of the wrong kind is
//   kept only as its type (an empty array or object: enough for the message), an
//   unknown key's value is not kept at all (only the first unknown key in sorted
//   order, which readScenario names), a point keeps at most 3 elements (enough to
//   be refused), `planner/params` at most kMaxParams keys;
// - obstacles past kMaxObstacles and rows past kMaxTrackPoints are counted, not kept;
// - all values are counted, up to kMaxValues, which bounds the time a file takes.
// It limits nesting, refuses duplicate keys where it keeps them, and keeps the
// pointer of where it is so its errors can name it. An error in an obstacle is kept
// and raised by readScenario in the place the file order gives it, as a
// whole-document reading would.
class Reader {
 public:
  using string_t = json::string_t;

  explicit Reader(std::size_t text_bytes) {
    // Room for as many obstacles as the text can hold ({"radius":1,"track":[[0,0,0]]}
    // is 31 bytes), so the vector never doubles while the text is held too; pages
    // never written are not taken.
    obstacles.reserve(std::min(ScenarioLimits::kMaxObstacles, text_bytes / 31));
  }

  json root;
  std::vector<Obstacle> obstacles;  // converted, in file order, up to the first bad one
  std::vector<std::uint8_t> id_given;
  std::size_t obstacle_count = 0;  // elements of /obstacles, stored or not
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

  bool start_object(std::size_t) { return start(false); }
  bool start_array(std::size_t) { return start(true); }
  bool key(string_t& k) {
    checkDepth();
    Frame& f = frames_.back();
    f.key = k;
    expect_key_ = false;
    slot_ = nullptr;
    child_ = Shape::kSkip;
    if (!f.node) return true;
    if (f.shape == Shape::kParams) {
      if (f.node->size() >= ScenarioLimits::kMaxParams)
        fail(pointer(),
             fmt::format("more than {} parameters (the limit)", ScenarioLimits::kMaxParams));
    } else if (f.shape != Shape::kOpaque && !among(k, keysOf(f.shape))) {
      if (!f.unknown || k < *f.unknown) f.unknown = k;  // readScenario names it
      return true;
    }
    if (f.shape == Shape::kOpaque) return true;
    if (f.node->contains(k)) fail(pointer(), "duplicate key");
    slot_ = &(*f.node)[k];
    child_ = childOf(f.shape, k);
    return true;
  }
  bool end_object() { return end(); }
  bool end_array() { return end(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    syntax_error = e.what();
    return false;
  }

  // The error for a text the guard cut off (`what`: "a string", "a number", ...),
  // which comes next where the reader is.
  Bad tooLong(TextGuard::Trip trip) const {
    std::string p = pointer();
    if (expect_key_) p = p.substr(0, p.rfind('/'));  // not the key before: the object
    const std::size_t max = ScenarioLimits::kMaxTokenBytes;
    std::string m;
    if (trip == TextGuard::Trip::kGap)
      m = fmt::format("more than {} bytes of white space, brackets and commas in a row (the limit)",
                      max);
    else
      m = fmt::format("{} longer than {} bytes (the limit)",
                      trip == TextGuard::Trip::kNumber ? "a number"
                      : expect_key_                    ? "a key"
                                                       : "a string",
                      max);
    return {p.empty() ? "/" : p, m};
  }

 private:
  // What a position of the format holds. kOpaque: a value of the wrong kind, kept
  // empty; kSkip: not kept.
  enum class Shape {
    kRoot,
    kWorld,
    kRobot,
    kPlanner,
    kSensing,
    kParams,
    kObstacles,
    kObstacle,
    kTrack,
    kRow,
    kPoint,
    kPolygons,
    kPolygon,
    kScalar,
    kOpaque,
    kSkip
  };
  struct Frame {
    json* node;  // nullptr: not kept
    bool array;
    Shape shape;
    std::size_t index = 0;
    std::string key;
    std::optional<std::string> unknown;  // the smallest key not allowed here
  };

  static Keys keysOf(Shape s) {
    switch (s) {
      case Shape::kRoot:
        return kRootKeys;
      case Shape::kWorld:
        return kWorldKeys;
      case Shape::kRobot:
        return kRobotKeys;
      case Shape::kPlanner:
        return kPlannerKeys;
      case Shape::kSensing:
        return kSensingKeys;
      case Shape::kObstacle:
        return kObstacleKeys;
      default:
        return {};
    }
  }
  // The shape of the value under key `k` (allowed there) of an object of shape `s`.
  static Shape childOf(Shape s, std::string_view k) {
    switch (s) {
      case Shape::kRoot:
        if (k == "world") return Shape::kWorld;
        if (k == "robot") return Shape::kRobot;
        if (k == "obstacles") return Shape::kObstacles;
        if (k == "planner") return Shape::kPlanner;
        if (k == "sensing") return Shape::kSensing;
        if (k == "static_polygons") return Shape::kPolygons;
        return Shape::kScalar;
      case Shape::kWorld:
        return k == "walls" ? Shape::kScalar : Shape::kPoint;
      case Shape::kRobot:
        return k == "start" || k == "goal" ? Shape::kPoint : Shape::kScalar;
      case Shape::kPlanner:
        return k == "params" ? Shape::kParams : Shape::kScalar;
      case Shape::kObstacle:
        if (k == "track") return Shape::kTrack;
        return k == "position" || k == "velocity" ? Shape::kPoint : Shape::kScalar;
      default:
        return Shape::kScalar;
    }
  }
  static bool isArrayShape(Shape s) {
    return s == Shape::kObstacles || s == Shape::kTrack || s == Shape::kRow || s == Shape::kPoint ||
           s == Shape::kPolygons || s == Shape::kPolygon;
  }

  void checkDepth() const {
    if (frames_.size() > static_cast<std::size_t>(ScenarioLimits::kMaxDepth))
      fail(pointer(), fmt::format("nested deeper than {} levels", ScenarioLimits::kMaxDepth));
  }
  // Every value, kept or not, is counted: what is not kept still takes the parser's time.
  void countValue() {
    if (++values_ > ScenarioLimits::kMaxValues)
      fail(pointer(),
           fmt::format("more than {} JSON values (the limit)", ScenarioLimits::kMaxValues));
  }

  // The shape the next value takes, from the frame it is in.
  Shape nextShape() {
    if (frames_.empty()) return Shape::kRoot;
    const Frame& f = frames_.back();
    if (!f.array) return child_;
    switch (f.shape) {
      case Shape::kObstacles:
        return element_stored_ ? Shape::kObstacle : Shape::kSkip;
      case Shape::kTrack:
        return Shape::kRow;
      case Shape::kPoint:
        return f.index < 3 ? Shape::kScalar : Shape::kSkip;
      // One more than a limit is kept, enough for readScenario to refuse it.
      case Shape::kPolygons:
        return f.index <= ScenarioLimits::kMaxPolygons ? Shape::kPolygon : Shape::kSkip;
      case Shape::kPolygon:
        return f.index <= ScenarioLimits::kMaxPolygonVertices &&
                       vertices_ <= ScenarioLimits::kMaxStaticVertices
                   ? Shape::kPoint
                   : Shape::kSkip;
      default:
        return Shape::kSkip;
    }
  }

  bool start(bool array) {
    checkDepth();
    countValue();
    if (!frames_.empty() && frames_.back().shape == Shape::kObstacles) beginElement();
    Shape shape = nextShape();
    json* node = nullptr;
    if (shape == Shape::kRow && !array) {
      endRow();  // a row that is an object: "must be [t, x, y]"
      shape = Shape::kSkip;
    } else if (shape == Shape::kRow) {
      row_n_ = 0;
    } else if (frames_.size() >= 2 && frames_.back().shape == Shape::kRow) {
      rowValue(array ? json::array() : json::object());
      shape = Shape::kSkip;
    } else if (shape != Shape::kSkip) {
      // The right kind is kept whole; a wrong one only as its type.
      const bool right =
          shape != Shape::kScalar && shape != Shape::kOpaque && isArrayShape(shape) == array;
      if (!right) shape = Shape::kOpaque;
      node = put(array ? json::array() : json::object());
      if (shape == Shape::kTrack) startTrack();
    }
    if (node && !frames_.empty() && frames_.back().shape == Shape::kPolygon) ++vertices_;
    frames_.push_back({node, array, shape, 0, {}, {}});
    expect_key_ = !array;
    return true;
  }

  bool value(json&& v) {
    checkDepth();
    countValue();
    if (!frames_.empty()) {
      Frame& f = frames_.back();
      if (f.shape == Shape::kObstacles) beginElement();
      if (f.shape == Shape::kRow)
        rowValue(std::move(v));
      else if (f.shape == Shape::kTrack)
        endRow();  // a row that is not an array
      else if (nextShape() != Shape::kSkip && f.node) {
        if (f.shape == Shape::kPolygon) ++vertices_;
        put(std::move(v));
      }
    } else {
      root = std::move(v);
    }
    completed();
    return true;
  }
  bool end() {
    Frame& f = frames_.back();
    if (f.node && f.unknown) (*f.node)[*f.unknown] = nullptr;
    if (f.shape == Shape::kRow) endRow();
    frames_.pop_back();
    completed();
    return true;
  }
  // A value has ended at the top frame: an obstacle is whole, or an index moves on.
  void completed() {
    if (frames_.empty()) return;
    Frame& f = frames_.back();
    if (f.shape == Shape::kObstacles) convertElement();
    if (f.array)
      ++f.index;
    else
      expect_key_ = true;
  }
  json* put(json&& v) {
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    Frame& f = frames_.back();
    if (f.shape == Shape::kObstacles) {
      element_ = std::move(v);
      return &element_;
    }
    if (!f.node) return nullptr;
    if (f.array) {
      auto& arr = f.node->get_ref<json::array_t&>();
      arr.push_back(std::move(v));
      return &arr.back();
    }
    if (!slot_) return nullptr;
    *slot_ = std::move(v);
    return slot_;
  }

  // An element of /obstacles begins.
  void beginElement() {
    ++obstacle_count;
    element_stored_ = obstacle_count <= ScenarioLimits::kMaxObstacles && !obstacle_error;
    track_ = TrackRead{};
  }
  void convertElement() {
    if (!element_stored_) return;
    const std::size_t i = frames_.back().index;
    try {
      const Node n{element_, "/obstacles/" + std::to_string(i)};
      obstacles.push_back(readObstacle(n, track_, track_points_));
      id_given.push_back(n.has("id") ? 1 : 0);
    } catch (const Bad& b) {
      obstacle_error = b;
      obstacle_error_index = i;
    }
    element_ = json();
    track_ = TrackRead{};
    element_stored_ = false;
  }

  void startTrack() { track_ = TrackRead{}; }
  void rowValue(json&& v) {
    if (row_n_ < row_.size()) row_[row_n_] = std::move(v);
    if (row_n_ <= row_.size()) ++row_n_;  // 4: too many, whatever follows
  }
  // A track row has ended (row_n_ values in row_): checked and kept, or counted.
  void endRow() {
    const std::size_t n = std::exchange(row_n_, 0);
    ++track_.rows;
    if (track_.error || track_.rows + track_points_ > ScenarioLimits::kMaxTrackPoints) return;
    double v[3] = {0, 0, 0};
    bool ok = n == 3;
    for (std::size_t k = 0; ok && k < 3; ++k) {
      ok = row_[k].is_number();
      if (ok) v[k] = row_[k].get<double>();
      ok = ok && v[k] >= -L && v[k] <= L;
    }
    const TrackPoint q{v[0], {v[1], v[2]}};
    const auto& pts = track_.points;
    if (ok && !pts.empty()) {
      ok = q.t > pts.back().t &&
           distance(q.p, pts.back().p) / (q.t - pts.back().t) <= ScenarioLimits::kMaxSpeed;
    }
    if (ok) {
      track_.points.push_back(q);
      return;
    }
    // The slow path, for the message only.
    const std::string ptr = rowPointer();
    try {
      if (n != 3) fail(ptr, "must be [t, x, y]");
      for (std::size_t k = 0; k < 3; ++k)
        Node{row_[k], ptr + "/" + std::to_string(k)}.number(-L, L);
      if (!(q.t > pts.back().t))
        fail(ptr + "/0",
             fmt::format("times must increase strictly ({} after {})", q.t, pts.back().t));
      fail(ptr,
           fmt::format("moves faster than {} from the point before", ScenarioLimits::kMaxSpeed));
    } catch (const Bad& b) {
      track_.error = b;
    }
  }
  // The pointer of the row that has just ended (in the track frame, or in its own).
  std::string rowPointer() const {
    std::string p = pointer();
    if (frames_.back().shape == Shape::kTrack) return p;  // a row that is not an array
    return p.substr(0, p.rfind('/'));                     // drop the row's own index
  }

  std::string pointer() const {
    std::string p;
    for (const auto& f : frames_) p += "/" + (f.array ? std::to_string(f.index) : f.key);
    return p;
  }

  std::vector<Frame> frames_;
  json* slot_ = nullptr;        // where the value after a key goes (nullptr: not kept)
  Shape child_ = Shape::kSkip;  // the shape of the value after a key
  bool expect_key_ = false;     // an object's key comes next
  json element_;                // the obstacle being read
  bool element_stored_ = false;
  TrackRead track_;               // the current obstacle's track
  std::array<json, 3> row_;       // the current row's values
  std::size_t row_n_ = 0;         // how many it has (4: more than 3)
  std::size_t track_points_ = 0;  // rows of the obstacles converted so far
  std::size_t values_ = 0;        // JSON values so far (arrays and objects too)
  std::size_t vertices_ = 0;      // elements of static_polygons' polygons kept
};

// The wall check, which needs the world, is made by readScenario.
Obstacle readObstacle(const Node& n, TrackRead& track, std::size_t& track_points) {
  n.object(kObstacleKeys);
  Obstacle o;
  if (n.has("id")) o.id = n.at("id").integer(-ScenarioLimits::kMaxId - 1, ScenarioLimits::kMaxId);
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
  if (track.rows > ScenarioLimits::kMaxTrackPoints)
    fail(tr.ptr, fmt::format("has {} points, more than the limit {}", track.rows,
                             ScenarioLimits::kMaxTrackPoints));
  if (track.rows == 0) fail(tr.ptr, "must have at least one [t, x, y] point");
  track_points += track.rows;
  if (track_points > ScenarioLimits::kMaxTrackPoints)
    fail(tr.ptr, fmt::format("the scenario has more than {} track points",
                             ScenarioLimits::kMaxTrackPoints));
  if (track.error) throw *track.error;
  o.track = std::move(track.points);
  if (o.track.capacity() > o.track.size() + o.track.size() / 4) o.track.shrink_to_fit();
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

// static_polygons: the shapes and limits; simplicity is checked by validateScenario.
std::vector<Polygon> readPolygons(const Node& ps) {
  if (!ps.j.is_array())
    fail(ps.ptr, "must be an array of polygons [[x, y], ...], not " + typeName(ps.j));
  if (ps.j.size() > ScenarioLimits::kMaxPolygons)
    fail(ps.ptr,
         fmt::format("has more than {} polygons (the limit)", ScenarioLimits::kMaxPolygons));
  std::vector<Polygon> out;
  std::size_t total = 0;
  for (std::size_t i = 0; i < ps.j.size(); ++i) {
    const Node p = ps.at(i);
    if (!p.j.is_array()) fail(p.ptr, "must be an array of [x, y] vertices, not " + typeName(p.j));
    if (p.j.size() < 3)
      fail(p.ptr, fmt::format("must have at least 3 vertices (has {})", p.j.size()));
    if (p.j.size() > ScenarioLimits::kMaxPolygonVertices)
      fail(p.ptr, fmt::format("has more than {} vertices (the limit)",
                              ScenarioLimits::kMaxPolygonVertices));
    total += p.j.size();
    if (total > ScenarioLimits::kMaxStaticVertices)
      fail(p.ptr, fmt::format("the polygons have more than {} vertices (the limit)",
                              ScenarioLimits::kMaxStaticVertices));
    Polygon poly;
    for (std::size_t k = 0; k < p.j.size(); ++k) poly.vertices.push_back(p.at(k).point(L));
    out.push_back(std::move(poly));
  }
  return out;
}

// /world: its bounds and walls.
void readWorld(const Node& w, Scenario& s) {
  w.object(kWorldKeys);
  if (!w.has("min")) fail("/world/min", "missing");
  if (!w.has("max")) fail("/world/max", "missing");
  s.world.bounds.min = w.at("min").point(L);
  s.world.bounds.max = w.at("max").point(L);
  if (!(s.world.bounds.min.x < s.world.bounds.max.x) ||
      !(s.world.bounds.min.y < s.world.bounds.max.y))
    fail("/world", "min must be below max on both axes");
  if (w.has("walls")) {
    const std::string walls = w.at("walls").string();
    if (walls == "bounce")
      s.world.walls = Walls::kBounce;
    else if (walls == "open")
      s.world.walls = Walls::kOpen;
    else
      fail("/world/walls", "must be \"bounce\" or \"open\"");
  }
}

// /robot: start and goal (inside the world), size, speed, sensing, goal knowledge, model
// and limits.
void readRobot(const Node& r, Scenario& s) {
  r.object(kRobotKeys);
  if (!r.has("start")) fail("/robot/start", "missing");
  if (!r.has("goal")) fail("/robot/goal", "missing");
  s.robot.start = r.at("start").point(L);
  s.robot.goal = r.at("goal").point(L);
  if (!s.world.bounds.contains(s.robot.start)) fail("/robot/start", "must be inside the world");
  if (!s.world.bounds.contains(s.robot.goal)) fail("/robot/goal", "must be inside the world");
  if (r.has("max_speed"))
    s.robot.max_speed = r.at("max_speed").number(0.0, ScenarioLimits::kMaxSpeed, true);
  if (r.has("radius")) s.robot.radius = r.at("radius").number(0.0, L);
  if (r.has("sensor_range")) s.robot.sensor_range = r.at("sensor_range").number(0.0, L, true);
  if (r.has("goal_tolerance")) s.robot.goal_tolerance = r.at("goal_tolerance").number(0.0, L);
  if (r.has("goal_knowledge")) {
    const std::string k = r.at("goal_knowledge").string();
    if (k == "position")
      s.robot.goal_knowledge = GoalKnowledge::kPosition;
    else if (k == "bearing")
      s.robot.goal_knowledge = GoalKnowledge::kBearing;
    else if (k == "none")
      s.robot.goal_knowledge = GoalKnowledge::kNone;
    else
      fail("/robot/goal_knowledge", "must be \"position\", \"bearing\" or \"none\"");
  }
  if (r.has("model")) {
    const std::string m = r.at("model").string();
    if (m == "holonomic")
      s.robot.model = RobotModel::kHolonomic;
    else if (m == "unicycle")
      s.robot.model = RobotModel::kUnicycle;
    else
      fail("/robot/model", "must be \"holonomic\" or \"unicycle\"");
  }
  // Absent limits are no limits; a unicycle's turn limits mean nothing to a holonomic robot.
  const bool unicycle = s.robot.model == RobotModel::kUnicycle;
  if (r.has("heading")) s.robot.heading = r.at("heading").number(-kMaxHeading, kMaxHeading);
  RobotLimits& lim = s.robot.limits;
  for (const auto& [key, field, turn] :
       {std::tuple{"max_angular_speed", &RobotLimits::max_angular_speed, true},
        std::tuple{"max_accel", &RobotLimits::max_accel, false},
        std::tuple{"max_angular_accel", &RobotLimits::max_angular_accel, true}}) {
    if (!r.has(key)) continue;
    if (turn && !unicycle)
      fail(std::string("/robot/") + key, "applies to \"model\": \"unicycle\" only");
    lim.*field = r.at(key).number(0.0, kMaxRate, true);
  }
}

// /obstacles, read already by the streaming reader: the wall check, which needs the
// world; duplicate ids; ids for those without one.
void readObstacles(const Node& os, Reader& rd, Scenario& s) {
  if (!os.j.is_array()) fail(os.ptr, "must be an array, not " + typeName(os.j));
  if (rd.obstacle_count > ScenarioLimits::kMaxObstacles)
    fail(os.ptr, fmt::format("has {} obstacles, more than the limit {}", rd.obstacle_count,
                             ScenarioLimits::kMaxObstacles));
  // The first obstacle whose id an earlier one has: ids sorted with their index.
  std::vector<std::pair<std::int64_t, std::size_t>> given;
  for (std::size_t i = 0; i < rd.obstacles.size(); ++i)
    if (rd.id_given[i]) given.emplace_back(rd.obstacles[i].id, i);
  std::sort(given.begin(), given.end());
  std::size_t dup = rd.obstacle_count;
  for (std::size_t k = 1; k < given.size(); ++k)
    if (given[k].first == given[k - 1].first) dup = std::min(dup, given[k].second);
  for (std::size_t i = 0; i < rd.obstacle_count; ++i) {
    if (rd.obstacle_error && rd.obstacle_error_index == i) throw *rd.obstacle_error;
    const Obstacle& o = rd.obstacles[i];
    const std::string ptr = "/obstacles/" + std::to_string(i);
    if (!o.tracked() && s.world.walls == Walls::kBounce && !s.world.bounds.contains(o.position))
      fail(ptr + "/position", "must be inside the world when its walls bounce");
    if (i == dup) fail(ptr + "/id", fmt::format("duplicate id {}", o.id));
  }
  s.obstacles = std::move(rd.obstacles);
  // Obstacles without an id are numbered after the largest given one; the numbers
  // must stay within the id limit, or the scenario could not be written back.
  std::int64_t next = given.empty() ? 1 : std::max<std::int64_t>(1, given.back().first + 1);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    if (rd.id_given[i]) continue;
    if (next > ScenarioLimits::kMaxId)
      fail(fmt::format("/obstacles/{}", i),
           fmt::format("has no id, and the ids after the largest given one ({}) pass the limit "
                       "{}; give it an id",
                       given.back().first, ScenarioLimits::kMaxId));
    s.obstacles[i].id = next++;
  }
}

// /static_map (a map_server YAML file beside the scenario `name`) and /static_polygons.
std::shared_ptr<StaticMap> readStatics(const Node& n, Scenario& s, std::string_view name) {
  auto statics = std::make_shared<StaticMap>();
  if (n.has("static_map")) {
    const Node m = n.at("static_map");
    s.static_map = m.string();
    if (s.static_map.empty()) fail(m.ptr, "must name a map_server YAML file");
    const std::filesystem::path mp(s.static_map);
    const std::string path =
        mp.is_absolute() ? mp.string()
                         : (std::filesystem::path(std::string(name)).parent_path() / mp).string();
    LoadedMap map = loadRosMap(path);
    if (!map.grid) fail(m.ptr, map.error);
    statics->grid = std::move(*map.grid);
  }
  if (n.has("static_polygons")) statics->polygons = readPolygons(n.at("static_polygons"));
  return statics;
}

// /planner: its name, seed and parameters.
void readPlanner(const Node& p, Scenario& s) {
  p.object(kPlannerKeys);
  if (p.has("name")) s.planner.name = p.at("name").string();
  if (p.has("seed"))
    s.planner.seed = static_cast<std::uint64_t>(
        p.at("seed").integer(0, std::numeric_limits<std::int64_t>::max()));
  if (p.has("params")) {
    const Node ps = p.at("params");
    if (!ps.j.is_object()) fail(ps.ptr, "must be an object, not " + typeName(ps.j));
    for (const auto& [k, v] : ps.j.items())
      s.planner.params.push_back({k, readParam(ps.at(k)), ps.at(k).ptr});
  }
}

// /sensing: detections or a laser, noise, dropout, latency, velocities, seed.
SensingSpec readSensing(const Node& sn, const Scenario& s) {
  sn.object(kSensingKeys);
  SensingSpec sp;
  if (sn.has("model")) {
    const std::string m = sn.at("model").string();
    if (m == "laser")
      sp.model = SensingModel::kLaser;
    else if (m != "detections")
      fail("/sensing/model", "must be \"detections\" or \"laser\"");
  }
  const bool laser = sp.model == SensingModel::kLaser;
  for (const auto k : laser ? Keys(kDetectionKeys) : Keys(kLaserKeys))
    if (sn.has(k))
      fail(sn.at(k).ptr,
           laser ? "is not for model \"laser\" (its keys: beams, range_noise, max_range, fov, "
                   "seed)"
                 : "is for model \"laser\" only (give \"model\": \"laser\")");
  if (laser) {
    LaserSpec& l = sp.laser;
    if (sn.has("beams")) l.beams = static_cast<int>(sn.at("beams").integer(1, kMaxLaserBeams));
    if (sn.has("range_noise")) l.range_noise = sn.at("range_noise").number(0.0, L);
    l.max_range = s.robot.sensor_range;
    if (sn.has("max_range")) l.max_range = sn.at("max_range").number(0.0, L, true);
    if (sn.has("fov")) {
      // 2 pi as typed (6.2832) is the full circle.
      constexpr double kTurn = 2.0 * std::numbers::pi;
      const Node f = sn.at("fov");
      l.fov = std::min(f.number(0.0, kTurn + kFovSlack, true), kTurn);
    }
  }
  if (sn.has("position_noise")) sp.position_noise = sn.at("position_noise").number(0.0, L);
  if (sn.has("dropout")) {
    const Node d = sn.at("dropout");
    sp.dropout = d.number(0.0, 1.0);
    if (sp.dropout == 1.0)
      fail(d.ptr, "must be below 1 (an obstacle missed in every cycle is never seen)");
  }
  if (sn.has("latency"))
    sp.latency = static_cast<int>(sn.at("latency").integer(0, kMaxSensingLatency));
  if (sn.has("velocity")) {
    const std::string v = sn.at("velocity").string();
    if (v == "given")
      sp.velocity = VelocitySource::kGiven;
    else if (v == "estimated")
      sp.velocity = VelocitySource::kEstimated;
    else
      fail("/sensing/velocity", "must be \"given\" or \"estimated\"");
  }
  if (sn.has("seed"))
    sp.seed = static_cast<std::uint64_t>(
        sn.at("seed").integer(0, std::numeric_limits<std::int64_t>::max()));
  return sp;
}

Scenario readScenario(const json& root, Reader& rd, std::string_view name) {
  const Node n{root, ""};
  n.object(kRootKeys);
  if (!n.has("format")) fail("/format", "missing; must be \"gaplan-scenario/1\"");
  if (n.at("format").string() != "gaplan-scenario/1")
    fail("/format", "must be \"gaplan-scenario/1\"");
  Scenario s;
  if (n.has("name")) s.name = n.at("name").string();
  if (!n.has("world")) fail("/world", "missing");
  readWorld(n.at("world"), s);
  if (n.has("time_step")) s.time_step = n.at("time_step").number(0.0, 1e6, true);
  if (n.has("max_steps"))
    s.max_steps = static_cast<int>(n.at("max_steps").integer(1, ScenarioLimits::kMaxSteps));
  if (!n.has("robot")) fail("/robot", "missing");
  readRobot(n.at("robot"), s);
  if (n.has("obstacles")) readObstacles(n.at("obstacles"), rd, s);
  if (n.has("static_map") || n.has("static_polygons")) s.world.statics = readStatics(n, s, name);
  if (n.has("planner")) readPlanner(n.at("planner"), s);
  if (n.has("sensing")) s.sensing = readSensing(n.at("sensing"), s);
  if (auto e = validateScenario(s); !e.empty()) {
    const auto colon = e.find(": ");
    fail(e.substr(0, colon), e.substr(colon + 2));
  }
  // Among static geometry, constant-velocity obstacles bounce off it (over the run).
  bounceOffStatics(s.obstacles, s.world, (s.max_steps + 1.0) * s.time_step);
  return s;
}

// "" when the polygon is simple (no two edges meet but neighbours at their shared
// vertex, no edge of zero length, some area), else why not. n^2 / 2 edge pairs: the
// vertex limits bound it.
std::string polygonProblem(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 3) return fmt::format("must have at least 3 vertices (has {})", n);
  double area2 = 0;  // twice the signed area; meaningful once the polygon is simple
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % n];
    if (a == b) return fmt::format("vertices {} and {} are the same point", i, (i + 1) % n);
    area2 += cross(a, b);
  }
  const auto orient = [](Vec2 a, Vec2 b, Vec2 c) {
    const double o = cross(b - a, c - a);
    return (o > 0) - (o < 0);
  };
  const auto onSegment = [](Vec2 a, Vec2 b, Vec2 p) {  // p collinear with a-b
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
  };
  const auto meet = [&](Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
              o4 = orient(c, d, b);
    if (o1 != o2 && o3 != o4) return true;
    return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
           (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
  };
  for (std::size_t i = 0; i < n; ++i) {
    // The next edge shares b: they overlap only when it turns straight back.
    const Vec2 a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
    if (orient(a, b, c) == 0 && dot(b - a, c - b) < 0)
      return fmt::format("edges {} and {} fold back on each other", i, (i + 1) % n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % n];
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through vertex 0
      if (meet(a, b, v[j], v[(j + 1) % n]))
        return fmt::format("is not simple: edges {} and {} cross or touch", i, j);
    }
  }
  if (area2 == 0) return "has no area";
  return {};
}

}  // namespace

std::string validateScenario(const Scenario& s) {
  if (s.world.statics) {
    const StaticMap& m = *s.world.statics;
    for (std::size_t i = 0; i < m.polygons.size(); ++i)
      if (auto e = polygonProblem(m.polygons[i].vertices); !e.empty())
        return fmt::format("/static_polygons/{}: {}", i, e);
    if (!m.grid.empty()) {
      const OccupancyGrid& g = m.grid;
      const Vec2 size{g.width * g.resolution, g.height * g.resolution};
      const Vec2 hi = g.origin + size;
      const Vec2 ws = s.world.bounds.size();
      if (!(std::abs(g.origin.x) <= L && std::abs(g.origin.y) <= L && std::abs(hi.x) <= L &&
            std::abs(hi.y) <= L))
        return fmt::format("/static_map: the map's corners must be within {} of 0", L);
      if (size.x > MapLimits::kMaxWorldRatio * ws.x || size.y > MapLimits::kMaxWorldRatio * ws.y)
        return fmt::format(
            "/static_map: the map ({} x {}) is more than {} times the world ({} x {}) on a side; "
            "crop it to the world",
            size.x, size.y, MapLimits::kMaxWorldRatio, ws.x, ws.y);
      if (hi.x <= s.world.bounds.min.x || hi.y <= s.world.bounds.min.y ||
          g.origin.x >= s.world.bounds.max.x || g.origin.y >= s.world.bounds.max.y)
        return fmt::format("/static_map: the map ([{}, {}] to [{}, {}]) does not overlap the world",
                           g.origin.x, g.origin.y, hi.x, hi.y);
    }
    // The robot's disc must start and end clear of the static geometry (touching is
    // allowed; a point robot must not be on it).
    const double r = s.robot.radius;
    for (const auto& [ptr, p] :
         {std::pair{"/robot/start", s.robot.start}, std::pair{"/robot/goal", s.robot.goal}}) {
      const double d = m.distance(p, r + 1.0);
      if (d < r || d == 0)
        return fmt::format(
            "{}: inside static geometry (the robot's disc of radius {} overlaps it; its centre is "
            "{:.6g} from it)",
            ptr, r, d);
    }
  }
  // The robot's disc must start and end inside the world: its edge counts as a contact
  // (the simulator's), so a start across it would touch before the first step.
  if (s.robot.radius > 0) {
    for (const auto& [ptr, p] :
         {std::pair{"/robot/start", s.robot.start}, std::pair{"/robot/goal", s.robot.goal}}) {
      const double d = s.world.bounds.inset(p);
      if (d < s.robot.radius)
        return fmt::format(
            "{}: the robot's disc (radius {}) crosses the world's edge (its centre is {:.6g} from "
            "it)",
            ptr, s.robot.radius, d);
    }
  }
  if (s.sensing && s.sensing->model == SensingModel::kLaser)
    if (auto e = s.sensing->laser.validate(); !e.empty()) return "/sensing/" + e;
  const double half_cells = s.robot.sensor_range / s.step();
  if (half_cells > ScenarioLimits::kMaxMapHalfCells)
    return fmt::format(
        "/robot/sensor_range: sensor_range / (max_speed x time_step) is {:.0f}; at most {} "
        "(the local map would be too large)",
        half_cells, ScenarioLimits::kMaxMapHalfCells);
  if (static_cast<double>(s.max_steps) * s.time_step > 1e12)
    return "/max_steps: max_steps x time_step is too large";
  return {};
}

LoadedScenario parseScenario(std::string_view text, std::string_view name) {
  LoadedScenario out;
  try {
    Reader rd(text.size());
    TextGuard guard;
    const GuardedText first(text.data(), &guard), last(text.data() + text.size(), &guard);
    if (!json::sax_parse(first, last, &rd, nlohmann::detail::input_format_t::json, true, false)) {
      if (guard.tripped != TextGuard::Trip::kNone) throw rd.tooLong(guard.tripped);
      out.error =
          fmt::format("{}: /: not valid JSON: {}", name, io_detail::jsonReason(rd.syntax_error));
      return out;
    }
    out.scenario = readScenario(rd.root, rd, name);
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
            {"sensor_range", s.robot.sensor_range}};
  // Written as the value it has, unless that passes the limit a file's goal_tolerance
  // has (only the default, half a step, can: up to 5e11); left out, it reads back as
  // the same default.
  if (s.goalTolerance() <= L) r["goal_tolerance"] = s.goalTolerance();
  if (s.robot.goal_knowledge != GoalKnowledge::kPosition)
    r["goal_knowledge"] = s.robot.goal_knowledge == GoalKnowledge::kBearing ? "bearing" : "none";
  // The robot model's keys only when they are not the defaults, so today's files write as before.
  if (s.robot.model == RobotModel::kUnicycle) r["model"] = "unicycle";
  if (!std::isnan(s.robot.heading)) r["heading"] = s.robot.heading;
  const RobotLimits& lim = s.robot.limits;
  if (std::isfinite(lim.max_angular_speed)) r["max_angular_speed"] = lim.max_angular_speed;
  if (std::isfinite(lim.max_accel)) r["max_accel"] = lim.max_accel;
  if (std::isfinite(lim.max_angular_accel)) r["max_angular_accel"] = lim.max_angular_accel;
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
  if (s.world.statics) {
    const StaticMap& m = *s.world.statics;
    if (!m.grid.empty() && s.static_map.empty())
      throw std::invalid_argument(
          "scenarioToJson: a static grid without a file (write it and set static_map)");
    if (!m.polygons.empty()) {
      json ps = json::array();
      for (const auto& p : m.polygons) {
        json vs = json::array();
        for (const Vec2 v : p.vertices) vs.push_back({v.x, v.y});
        ps.push_back(vs);
      }
      j["static_polygons"] = ps;
    }
  }
  if (!s.static_map.empty()) j["static_map"] = s.static_map;
  json params = json::object();
  for (const auto& p : s.planner.params)
    std::visit([&](const auto& v) { params[p.key] = v; }, p.value);
  j["planner"] = {{"name", s.planner.name}, {"seed", s.planner.seed}, {"params", params}};
  if (s.sensing && s.sensing->model == SensingModel::kLaser) {
    const SensingSpec& sp = *s.sensing;
    j["sensing"] = {{"model", "laser"},
                    {"beams", sp.laser.beams},
                    {"range_noise", sp.laser.range_noise},
                    {"max_range", sp.laser.max_range},
                    {"fov", sp.laser.fov},
                    {"seed", sp.seed}};
  } else if (s.sensing) {
    const SensingSpec& sp = *s.sensing;
    j["sensing"] = {{"position_noise", sp.position_noise},
                    {"dropout", sp.dropout},
                    {"latency", sp.latency},
                    {"velocity", sp.velocity == VelocitySource::kEstimated ? "estimated" : "given"},
                    {"seed", sp.seed}};
  }
  return j.dump(indent);
}

}  // namespace gaplan
