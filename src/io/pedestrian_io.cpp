#include "gaplan/io/pedestrian_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "gaplan/io/scenario_io.hpp"
#include "gaplan/suite/crowds.hpp"
#include "read_regular_file.hpp"

namespace gaplan {
namespace {

// As scenario files.
constexpr std::size_t kMaxFileBytes = ScenarioLimits::kMaxFileBytes;
constexpr double kMaxCoordinate = ScenarioLimits::kMaxCoordinate;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// One row of the file: its point on the recording's clock, its frame and its line.
struct Row {
  TrackPoint q;
  double frame;
  std::size_t line;
};
using RowsById = std::map<std::int64_t, std::vector<Row>>;
constexpr const char* kField[4] = {"frame", "pedestrian_id", "x", "y"};

// The whitespace-separated fields of a line: how many, the first five of them kept.
int splitFields(std::string_view line, std::string_view (&fields)[5]) {
  int n = 0;
  for (std::size_t i = 0; i < line.size();) {
    while (i < line.size() && isSpace(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !isSpace(line[j])) ++j;
    if (n < 5) fields[n] = line.substr(i, j - i);
    ++n;
    i = j;
  }
  return n;
}

// A line's four fields as a row (frame and id integers, every value within the
// coordinate limit, the time too): "" and the row, or what is wrong ("NAME:LINE: ...").
std::string parseRow(const std::string_view (&fields)[5], std::string_view name,
                     std::size_t line_no, const RecordingClock& clock, std::int64_t& id, Row& row) {
  double v[4];
  for (int k = 0; k < 4; ++k) {
    const auto f = fields[k];
    const char* first = f.data();
    if (!f.empty() && *first == '+') ++first;
    const auto r = std::from_chars(first, f.data() + f.size(), v[k]);
    if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v[k]))
      return fmt::format("{}:{}: {}: not a number: \"{}\"", name, line_no, kField[k],
                         std::string(f.substr(0, 40)));
    if (std::abs(v[k]) > kMaxCoordinate)
      return fmt::format("{}:{}: {}: {} is beyond the limit {:g}", name, line_no, kField[k],
                         std::string(f.substr(0, 40)), kMaxCoordinate);
  }
  for (int k = 0; k < 2; ++k)
    if (std::floor(v[k]) != v[k])
      return fmt::format("{}:{}: {}: must be an integer (got {})", name, line_no, kField[k],
                         std::string(fields[k].substr(0, 40)));
  const double t = v[0] / clock.frame_step * clock.frame_seconds;
  // A scenario file holds times within the coordinate limit too; past it the clock is
  // nothing a recording means (and a window over it would be sampled without end).
  if (!(std::abs(t) <= kMaxCoordinate))
    return fmt::format(
        "{}:{}: frame: {} is {:g} s on the recording's clock (frame / frame_step x "
        "frame_seconds), beyond the limit {:g} s",
        name, line_no, std::string(fields[0].substr(0, 40)), t, kMaxCoordinate);
  id = static_cast<std::int64_t>(v[1]);
  row = {{t, {v[2], v[3]}}, v[0], line_no};
  return {};
}

// Every pedestrian's rows as its track, in frame order, into rec (its tracks, extent,
// begin and end): "" or what is wrong (a frame twice, a step faster than the limit).
std::string addTracks(RowsById& by_id, std::string_view name, PedestrianRecording& rec) {
  rec.extent = {
      {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
      {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
  rec.begin = std::numeric_limits<double>::infinity();
  rec.end = -std::numeric_limits<double>::infinity();
  rec.tracks.reserve(by_id.size());
  for (auto& [id, rows] : by_id) {
    std::stable_sort(rows.begin(), rows.end(),
                     [](const Row& a, const Row& b) { return a.frame < b.frame; });
    PedestrianTrack tr;
    tr.id = id;
    tr.points.reserve(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i > 0 && !(rows[i].q.t > rows[i - 1].q.t)) {
        const auto& a = rows[i - 1].line < rows[i].line ? rows[i - 1] : rows[i];
        const auto& b = rows[i - 1].line < rows[i].line ? rows[i] : rows[i - 1];
        return fmt::format("{}:{}: pedestrian {} appears twice in frame {} (first on line {})",
                           name, b.line, id, b.frame, a.line);
      }
      const TrackPoint& q = rows[i].q;
      // As a scenario file's track: no faster than the speed limit between two rows.
      // A relative slack below the limit: a window's clipped and shifted times round, and
      // the scenario file reader must still take what import-tracks writes.
      if (i > 0 && distance(q.p, rows[i - 1].q.p) / (q.t - rows[i - 1].q.t) >
                       ScenarioLimits::kMaxSpeed * (1 - 1e-9))
        return fmt::format(
            "{}:{}: pedestrian {} moves faster than {:g} m/s from frame {} (line {})", name,
            rows[i].line, id, ScenarioLimits::kMaxSpeed, rows[i - 1].frame, rows[i - 1].line);
      tr.points.push_back(q);
      rec.extent.min = {std::min(rec.extent.min.x, q.p.x), std::min(rec.extent.min.y, q.p.y)};
      rec.extent.max = {std::max(rec.extent.max.x, q.p.x), std::max(rec.extent.max.y, q.p.y)};
    }
    rec.begin = std::min(rec.begin, tr.points.front().t);
    rec.end = std::max(rec.end, tr.points.back().t);
    rec.tracks.push_back(std::move(tr));
  }
  return {};
}

}  // namespace

LoadedRecording parseRecording(std::string_view text, std::string_view name,
                               const RecordingClock& clock) {
  LoadedRecording out;
  if (auto e = clock.validate(); !e.empty()) {
    out.error = fmt::format("{}: {}", name, e);
    return out;
  }
  RowsById by_id;
  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++line_no;
    std::string_view fields[5];
    const int n = splitFields(line, fields);
    if (n == 0) continue;
    if (n != 4) {
      out.error = fmt::format("{}:{}: expected 4 fields (frame, pedestrian_id, x, y), got {}", name,
                              line_no, n);
      return out;
    }
    std::int64_t id = 0;
    Row row{};
    out.error = parseRow(fields, name, line_no, clock, id, row);
    if (!out.error.empty()) return out;
    by_id[id].push_back(row);
  }
  if (by_id.empty()) {
    out.error =
        fmt::format("{}: no pedestrian rows (expected lines \"frame pedestrian_id x y\")", name);
    return out;
  }
  PedestrianRecording rec;
  rec.name = sceneName(name);
  rec.clock = clock;
  out.error = addTracks(by_id, name, rec);
  if (!out.error.empty()) return out;
  out.recording = std::move(rec);
  return out;
}

LoadedRecording loadRecording(const std::string& path, const RecordingClock& clock) {
  LoadedRecording out;
  std::string text;
  if (auto e = io_detail::readRegularFile(path, kMaxFileBytes, text); !e.empty()) {
    out.error = std::move(e);
    return out;
  }
  return parseRecording(text, path, clock);
}

LoadedRecording loadCrowdScene(const std::string& data_dir, std::string_view scene) {
  for (const auto& sc : crowdScenes())
    if (sc.name == scene)
      return loadRecording(
          (std::filesystem::path(data_dir) / (std::string(sc.name) + ".txt")).string(), sc.clock);
  LoadedRecording out;
  std::string names;
  for (const auto& sc : crowdScenes()) names += (names.empty() ? "" : ", ") + std::string(sc.name);
  out.error = fmt::format("{}: not a crowds scene (the scenes are {})", scene, names);
  return out;
}

LoadedCrowds loadCrowds(const std::string& data_dir) {
  LoadedCrowds out;
  for (const auto& sc : crowdScenes()) {
    LoadedRecording r = loadCrowdScene(data_dir, sc.name);
    if (!r.recording) {
      out.recordings.clear();
      out.error = r.error;
      return out;
    }
    out.recordings.push_back(std::move(*r.recording));
  }
  return out;
}

}  // namespace gaplan
