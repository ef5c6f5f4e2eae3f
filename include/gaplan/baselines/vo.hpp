#pragma once
// Velocity obstacles for moving discs (Fiorini and Shiller; non-reciprocal: the
// obstacles do not react). Each cycle samples candidate velocities and keeps the
// admissible one closest to the preferred velocity (at max_speed towards the
// goal); a velocity is admissible when it touches no visible obstacle, each
// assumed to keep its present velocity, within the time horizon. When none is,
// it takes the one that puts the first contact furthest away.

#include <cstdint>
#include <string>
#include <vector>

#include "gaplan/planning/params.hpp"
#include "gaplan/costmap/static_field.hpp"
#include "gaplan/planning/planner.hpp"

namespace gaplan {

struct VoParams {
  // Time horizon, s, [0, 1000]: a velocity is admissible when its first contact with a
  // moving obstacle is further away than this. Longer is more cautious: it dodges
  // earlier and wider, and in a dense crowd may leave no admissible velocity but the
  // least bad one. Run time unchanged.
  double time_horizon = 10.0;
  // Candidate speeds, 1-100, evenly spaced in (0, max_speed], plus standing still. Run
  // time linear in it.
  int speeds = 8;
  // Candidate headings, 4-1440, evenly spaced around the preferred one. Finer finds
  // narrower gaps; run time linear in it.
  int headings = 72;
  // Extra clearance added to every obstacle's radius, world units, 0-100: covers the
  // obstacles turning at walls, which the constant-velocity prediction misses. Larger
  // is safer and detours more.
  double margin = 0.1;
  // Static geometry's horizon, cycles, 1-1000: walls do not move, so only a contact
  // within this many cycles makes a velocity inadmissible (RVO2's timeHorizonObst). Over
  // the moving obstacles' horizon every velocity into a pocket touches a wall, and the
  // robot would stand still.
  int static_horizon = 1;
  // Steps of the chosen velocity written into Plan::path, 1-1000 (only the first is
  // executed; the rest are for pictures and the unicycle's tracker).
  int path_steps = 10;

  std::string validate() const;
};

// Its parameters, declared once (ranges, units, docs).
const ParamTable<VoParams>& voParamTable();
// Applies named values (scenario "params", --param); returns "" or "ORIGIN: what is wrong".
std::string applyVoParams(const ParamSet& set, VoParams& p);

class VoPlanner final : public Planner {
 public:
  explicit VoPlanner(VoParams params = {});

  std::string_view name() const override { return "vo"; }
  void reset(std::uint64_t) override { field_.clear(); }
  void prepare(const PlanningProblem& problem) override {
    prepareStaticField(field_, problem, headingFieldSpec(problem));
  }
  using Planner::plan;
  bool plan(const PlanningProblem& problem, const Deadline& deadline, Plan& out) override;

  const VoParams& params() const { return params_; }
  // The velocity chosen in the last cycle, and the preferred one it was measured against.
  Vec2 chosen() const { return chosen_; }
  Vec2 preferred() const { return preferred_; }
  // The first contact of velocity v with the problem's obstacles (grown by the
  // margin), s; infinity when none.
  double timeToFirstContact(const PlanningProblem& problem, Vec2 v) const;

 private:
  VoParams params_;
  Vec2 chosen_, preferred_;
  StaticField field_;  // the static map's way round, for the preferred velocity
};

}  // namespace gaplan
