#include "gaplan/suite/pedestrians.hpp"

#include <cmath>

namespace gaplan {
namespace {

std::string baseName(std::string_view path) {
  const auto slash = path.find_last_of('/');
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

}  // namespace

std::string sceneName(std::string_view path) {
  std::string b = baseName(path);
  const auto dot = b.find_last_of('.');
  if (dot != std::string::npos && dot > 0) b.resize(dot);
  return b;
}

std::string RecordingClock::validate() const {
  if (!(frame_seconds > 0.0) || !std::isfinite(frame_seconds)) return "frame_seconds: must be > 0";
  if (!(frame_step > 0.0) || !std::isfinite(frame_step)) return "frame_step: must be > 0";
  return {};
}

std::optional<RecordingClock> knownClock(std::string_view file_name) {
  const std::string s = sceneName(file_name);
  if (s == "biwi_eth") return RecordingClock{10.0 / 15.0, 10.0};
  if (s == "biwi_hotel" || s == "crowds_zara01" || s == "crowds_zara02" || s == "students003")
    return RecordingClock{0.4, 10.0};
  return std::nullopt;
}

}  // namespace gaplan
