#pragma once
// The dynamic window approach (Fox, Burgard and Thrun): sample velocities inside the
// window the robot can reach this cycle (a point robot: speed x heading; a unicycle:
// forward speed x turn rate, its arcs rolled out in chords, as Fox et al. do),
// roll each out over a horizon against constant-velocity predictions of the
// visible obstacles, drop those that collide, and keep the best weighted sum of
// heading to the goal, clearance and speed.

#include <cstdint>
#include <string>
#include <vector>

#include "gaplan/planning/budget.hpp"
#include "gaplan/planning/params.hpp"
#include "gaplan/costmap/static_field.hpp"
#include "gaplan/planning/planner.hpp"

namespace gaplan {

struct DwaParams {
  // Rollout horizon, s, (0, 100]: each candidate velocity is held this long against the
  // obstacles' predicted motion. Longer sees collisions earlier but rejects more
  // velocities, so the robot detours more. Run time unchanged (closed-form rollouts).
  double horizon = 2.0;
  // Candidate speeds, 1-100, evenly spaced in (0, max_speed], plus standing still (a
  // unicycle: speeds + 1 forward speeds across its window). Run time linear in it.
  int speeds = 6;
  // Candidate headings, 4-1440, evenly spaced around the goal direction (a unicycle:
  // turn rates across its window). Finer finds narrower gaps; run time linear in it.
  int headings = 48;
  // Largest change of velocity per cycle, world units/s^2, >= 0; 0: unlimited (a point
  // robot). > 0 restricts the window around the last velocity.
  double max_accel = 0.0;
  // Score weights, each >= 0 (no unit: each term is in [0, 1]): heading (1 towards the
  // goal, 0 away), clearance (smallest gap over the horizon, capped at clearance_cap and
  // divided by it) and speed (as a share of max_speed). Raising one trades the others:
  // clearance keeps wider berths, speed and heading arrive sooner.
  double heading_weight = 1.0;
  double clearance_weight = 0.6;
  double speed_weight = 0.3;
  // The clearance that scores full marks, world units, > 0: gaps beyond it count as
  // equally good, so a smaller cap lets the robot pass closer.
  double clearance_cap = 3.0;
  // Extra clearance added to every obstacle's radius, world units, 0-100: a velocity
  // whose rollout comes within it is refused. Larger is safer and detours more.
  double margin = 0.1;

  std::string validate() const;
};

// Its parameters, declared once (ranges, units, docs).
const ParamTable<DwaParams>& dwaParamTable();
// Applies named values (scenario "params", --param); returns "" or "ORIGIN: what is wrong".
std::string applyDwaParams(const ParamSet& set, DwaParams& p);

// The rollout a plan returns holds at most this many points after the robot (one a
// cycle): the simulator executes only the first, and a horizon of 100 s over a
// time_step of 1e-5 s would be 10^7 points a cycle.
inline constexpr int kMaxDwaPathPoints = 1000;

// What dwa will hold at most: its plan's points.
Need dwaNeed(const DwaParams& p, const ProblemShape& shape);

class DwaPlanner final : public Planner {
 public:
  explicit DwaPlanner(DwaParams params = {});

  std::string_view name() const override { return "dwa"; }
  void reset(std::uint64_t seed) override;
  void prepare(const PlanningProblem& problem) override {
    prepareStaticField(field_, problem, headingFieldSpec(problem));
  }
  using Planner::plan;
  bool plan(const PlanningProblem& problem, const Deadline& deadline, Plan& out) override;

  const DwaParams& params() const { return params_; }
  Vec2 chosen() const { return last_velocity_; }

 private:
  // The unicycle's window: (v, w) pairs, each arc rolled out against the obstacles.
  bool planUnicycle(const PlanningProblem& pr, Vec2 dir, double dist, const Deadline& deadline,
                    Plan& out);

  DwaParams params_;
  Vec2 last_velocity_;
  std::vector<Vec2> rollout_;  // a candidate arc's chord ends (sized once)
  StaticField field_;          // the static map's way round, for the heading
};

}  // namespace gaplan
