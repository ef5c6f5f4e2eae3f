#include "gaplan/io/result_io.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "gaplan/suite/bench.hpp"

namespace gaplan {

using json = nlohmann::json;

std::string runResultToJson(const Scenario& s, std::string_view planner, const RunResult& r) {
  const Timing t = timingOf(r.plan_ms);
  json j;
  j["scenario"] = s.name;
  j["planner"] = std::string(planner);
  j["seed"] = s.planner.seed;
  j["reached"] = r.reached;
  j["steps"] = r.steps;
  j["path_length"] = r.path_length;
  j["collisions"] = r.collisions;
  j["collisions_moving"] = r.collisions_moving;
  j["collisions_static"] = r.collisions_static;
  j["collision_steps"] = r.collision_steps;
  // JSON has no infinity: null when no obstacle was ever in range.
  const double clearance = reportedClearance(r);
  j["min_clearance"] = std::isfinite(clearance) ? json(clearance) : json(nullptr);
  j["final_position"] = {r.final_position.x, r.final_position.y};
  j["plan_ms"] = {{"median", t.median}, {"p99", t.p99}, {"max", t.max}, {"prepare", r.prepare_ms}};
  return j.dump();
}

std::string traceLine(const StepRecord& rec) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(
      out, "{{\"step\":{},\"t\":{},\"robot\":[{},{}],\"next\":[{},{}],\"contact\":{},\"cost\":{},",
      rec.step, rec.time, rec.robot.x, rec.robot.y, rec.next.x, rec.next.y, rec.contact,
      std::isfinite(rec.plan->cost) ? rec.plan->cost : 0.0);
  // The heading at the step's start and the command driven over it (world/robot.hpp).
  if (rec.model == RobotModel::kUnicycle)
    fmt::format_to(out, "\"heading\":{},\"command\":{{\"v\":{},\"w\":{}}},", rec.heading,
                   rec.command.v, rec.command.w);
  else
    fmt::format_to(out, "\"heading\":{},\"command\":{{\"vx\":{},\"vy\":{}}},", rec.heading,
                   rec.command.velocity.x, rec.command.velocity.y);
  fmt::format_to(out, "\"path\":[");
  for (std::size_t i = 0; i < rec.plan->path.size(); ++i)
    fmt::format_to(out, "{}[{},{}]", i ? "," : "", rec.plan->path[i].x, rec.plan->path[i].y);
  fmt::format_to(out, "],\"obstacles\":[");
  for (std::size_t i = 0; i < rec.visible.size(); ++i) {
    const auto& o = rec.visible[i];
    fmt::format_to(out, "{}{{\"id\":{},\"p\":[{},{}],\"v\":[{},{}],\"r\":{}}}", i ? "," : "", o.id,
                   o.position.x, o.position.y, o.velocity.x, o.velocity.y, o.radius);
  }
  fmt::format_to(out, "]}}");
  return fmt::to_string(b);
}

}  // namespace gaplan
