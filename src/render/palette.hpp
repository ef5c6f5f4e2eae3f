#pragma once
// The colours of every run picture: the SVG (run_svg.cpp) and the replay page
// (replay_html.cpp) take them from here, so a mark means the same in both.

#include <array>
#include <string_view>
#include <utility>

namespace gaplan::palette {

inline constexpr std::string_view kStart = "#2ca02c";     // start disc
inline constexpr std::string_view kGoal = "#c000c0";      // goal star and its tolerance ring
inline constexpr std::string_view kPlan = "#ff7f0e";      // a step's planned path (dashed)
inline constexpr std::string_view kContact = "#e00000";   // contact ring and cross
inline constexpr std::string_view kObstacle = "#6b6b6b";  // an obstacle disc
inline constexpr std::string_view kObstacleSeen =
    "#d62728";                                           // in the robot's sensor range (replay)
inline constexpr std::string_view kTrail = "#8a8a8a";    // obstacle trail
inline constexpr std::string_view kStatic = "#3f4a57";   // walls, occupied cells, solid polygons
inline constexpr std::string_view kSensor = "#1f5fbf";   // the sensor range ring
inline constexpr std::string_view kWorld = "#f7f7f4";    // the world's background
inline constexpr std::string_view kHeading = "#111111";  // the robot's heading (a wedge)
inline constexpr std::string_view kCommand = "#0b7a75";  // the commanded velocity (an arrow)
inline constexpr std::string_view kBelief =
    "#8c510a";  // an obstacle as the planner believed it (replay, dashed)
// The robot's path is coloured by time with svg::viridis in both pictures.

// For the replay page: name -> colour, each turned into a JavaScript constant.
inline constexpr std::array<std::pair<std::string_view, std::string_view>, 13> kNamed{{
    {"start", kStart},
    {"goal", kGoal},
    {"plan", kPlan},
    {"contact", kContact},
    {"obstacle", kObstacle},
    {"obstacleSeen", kObstacleSeen},
    {"trail", kTrail},
    {"static", kStatic},
    {"sensor", kSensor},
    {"world", kWorld},
    {"heading", kHeading},
    {"command", kCommand},
    {"belief", kBelief},
}};

}  // namespace gaplan::palette
