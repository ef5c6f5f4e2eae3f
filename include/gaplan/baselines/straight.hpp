#pragma once
// The floor: drive straight at the goal and ignore obstacles.

#include "gaplan/planning/planner.hpp"

namespace gaplan {

class StraightPlanner final : public Planner {
 public:
  std::string_view name() const override { return "straight"; }
  void reset(std::uint64_t) override {}
  using Planner::plan;
  bool plan(const PlanningProblem& problem, const Deadline& deadline, Plan& out) override;
};

}  // namespace gaplan
