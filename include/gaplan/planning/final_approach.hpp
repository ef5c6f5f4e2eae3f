#pragma once
// The last few steps to the goal, searched exactly. A planner on a grid of cells aims
// at the cell nearest the goal and scores it, not the goal or the disc around it that
// counts as arrival: next to a passing obstacle that cell can be blocked while the goal
// is free, or a step can reach the disc where the grid path takes two. Once the goal
// is a few steps away, the moves that far ahead are few enough to search outright,
// each checked as the safety filter checks the first step (swept against the visible
// obstacles' constant-velocity prediction).

#include <vector>

#include "gaplan/geometry/vec2.hpp"
#include "gaplan/planning/planner.hpp"
#include "gaplan/planning/safety.hpp"
#include "gaplan/world/observation.hpp"

namespace gaplan {

struct ApproachParams {
  // Arrivals within this many steps are searched for (1 .. kMaxSteps).
  int max_steps = 4;
  // Full steps tried from each point, in evenly spaced headings (4 .. kMaxHeadings),
  // besides waiting, the move straight at the goal and, from within a step of the
  // arrival disc, points of that disc.
  int headings = 16;
  // Clearance each move keeps, in robot steps, and the sigmas of an uncertain
  // obstacle's position it adds (moveIsSafe).
  double margin = 0.05;
  double sigmas = kUncertaintySigmas;
  // Moves checked at most; the search gives up (finds nothing) past it. 1000: a search
  // that finds no arrival checks them all, and at 20,000 one such cycle took 5 ms (table1,
  // seed 31337, run 29); table1's high density lost 0.01 avg steps at 1000 (seeds 1 and
  // 2026, 300 runs: 91.33 / 91.51 against 91.32 / 91.50).
  int max_moves = 1000;

  static constexpr int kMaxSteps = 16;
  static constexpr int kMaxHeadings = 64;
};

// The fewest steps, at most `bound` and params.max_steps, that take the robot from
// pr.robot to within pr.goal.tolerance of pr.goal.position (the goal's position must
// be known), every move safe by moveIsSafe at its time. Each move is a wait, a full
// step in one of params.headings headings, the straight move at the goal (onto it
// when it is within a step) or, when the arrival disc is within a step, a move onto
// one of `headings` points inside it. Writes {robot, p1, .., pk} to `path` and
// returns k; returns 0 and leaves `path` alone when it finds no such arrival (or the
// robot has arrived already), also when `until` passes during the search (the
// caller's planning deadline: the search gives up, the caller keeps its own plan).
// Allocates nothing when `path` has capacity for k + 1 points.
int finalApproach(const PlanningProblem& pr, const ApproachParams& params, int bound,
                  std::vector<Vec2>& path, const Deadline& until = Deadline::none());

// A plan {robot, robot, .., p1, p2, ..} (one point a step) that starts by waiting: the
// fewest safe steps (finalApproach, exact: tolerance 0) to the point it reaches `moves`
// moves after its waits, when they get there in fewer steps than the plan does; the plan
// then goes on from that point, sooner than it was made for, so its next 3 moves must be
// safe at their new times too. Replaces the start of `path` and returns true if so;
// otherwise leaves it alone. `scratch` holds the search's steps (no allocation when it
// has capacity for kMaxSteps + 1 points).
bool shortenWaits(const PlanningProblem& pr, const ApproachParams& params, int moves,
                  std::vector<Vec2>& path, std::vector<Vec2>& scratch,
                  const Deadline& until = Deadline::none());

}  // namespace gaplan
