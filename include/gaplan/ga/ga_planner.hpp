#pragma once
// The genetic algorithm of Koryakovskiy, Nguyen and Lee with a local map: a
// population of 3-point Bezier paths from the robot to the map's border, evolved
// by crossover where two paths intersect, Bezier mutation and taboo.

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "gaplan/costmap/local_map.hpp"
#include "gaplan/ga/exploration.hpp"
#include "gaplan/ga/ga_params.hpp"
#include "gaplan/geometry/random.hpp"
#include "gaplan/planning/budget.hpp"
#include "gaplan/planning/final_approach.hpp"
#include "gaplan/planning/planner.hpp"
#include "gaplan/planning/pursuit.hpp"
#include "gaplan/planning/safety.hpp"

namespace gaplan {

// A plan holds at most this many points (the simulator executes the first; a path
// over the largest default map has fewer than 9,000): a coarse map over a tiny step,
// one cell 10^9 steps, would otherwise give kMaxResampledPoints (64 MiB) a cycle.
inline constexpr std::size_t kMaxGaPlanPoints = std::size_t{1} << 16;

// What the GA will hold at most on a problem of this shape: its map (S x S cells,
// per time layer), the population's paths and the plan's points.
Need gaNeed(const GaParams& p, const ProblemShape& shape);

class GaPlanner final : public Planner {
 public:
  explicit GaPlanner(GaParams params = {}, std::uint64_t seed = 1);

  std::string_view name() const override { return "ga"; }
  void reset(std::uint64_t seed) override;
  void prepare(const PlanningProblem& problem) override;
  using Planner::plan;
  bool plan(const PlanningProblem& problem, const Deadline& deadline, Plan& out) override;
  const LocalMap* localMap() const override { return &map_; }

  const GaParams& params() const { return params_; }
  // Goal knowledge "none": what the planner has seen so far (reset by reset()).
  const ExplorationMemory& exploration() const { return explore_; }

  // The pieces of the algorithm, public so that tests can check each one.
  struct Individual {
    std::vector<Cell> cells;  // from the map centre to an end cell, 8-connected
    int delay = 0;            // steps to wait in the centre before setting off
    double cost = 0.0;
    bool used = false;
    int taboo_until = -1;    // taboo while the iteration counter is below this
    std::uint64_t hash = 0;  // of cells and delay: duplicates are found by it first
  };
  // A place where two paths may be cut and their tails swapped: after a[i] and after
  // b[j], where a[i] == b[j] (a shared cell) or where the moves a[i] -> a[i+1] and
  // b[j] -> b[j+1] are the two diagonals of one 2 x 2 block (they cross between cells).
  struct Cut {
    int i = 0, j = 0;
  };
  // What one selection (step 5.1 and its 5.3 or 5.4) did.
  struct Step {
    enum Kind { kStop, kMutation, kCrossover, kNoCut } kind = kStop;  // kStop: no A left
    int a = -1, b = -1;  // the parents' population indices
    int replaced = -1;   // crossover: the worst path that a child overwrote (-1: none)
    int inserted = 0;    // new paths that entered the population
  };
  // Builds the map and the initial population (steps 1 and 2).
  void initialise(const PlanningProblem& problem);
  // One generation (steps 4 and 5); returns its min and mean cost.
  GenerationStats generation();
  // Step 4, then step 5 one selection at a time (`iteration` counts from 0 within the
  // generation; generation() is beginGeneration() and MAX_ITER of these).
  void beginGeneration();
  Step select(int iteration);
  // A restart: all but the `keep` cheapest paths are replaced by new random 3-point
  // curves, half to the best end cell and half to any border cell.
  void restart(int keep);
  const std::vector<Individual>& population() const { return pop_; }
  const Individual& best() const;
  // Replaces path i of the population (tests build populations by hand); scores it.
  void setPath(int i, const std::vector<Cell>& cells, int delay = 0);
  // The cut points of a and b that give two new paths: not inside their shared prefix
  // or suffix (a cut there returns copies of the parents) and within the length cap.
  const std::vector<Cut>& cutPoints(const std::vector<Cell>& a, const std::vector<Cell>& b);
  // Crossover at a random cut point; false when there is none, or when every cut's
  // children (after removing loops) equal a parent.
  bool crossover(const std::vector<Cell>& a, const std::vector<Cell>& b, std::vector<Cell>& c1,
                 std::vector<Cell>& c2);
  // Bezier mutation of a middle gene; false when the path is too short.
  bool mutate(const std::vector<Cell>& in, std::vector<Cell>& out);
  // Driven plans (GaParams::drive; ga/drive.cpp). A speed profile: drive at `speed` of
  // the top speed; from `slow_at` cycles after setting off (-1: never) at `slow` of it
  // (0: stop there, turning towards the path). `reverse`: back straight up at `speed`
  // instead (a unicycle).
  struct Profile {
    double speed = 1.0;
    int slow_at = -1;
    double slow = 0.0;
    bool reverse = false;
  };
  // The profiles every driven path is rolled out with.
  static std::span<const Profile> profiles();
  // Whether this cycle's plan is driven (set by initialise).
  bool driven() const { return drive_.on; }
  int rolloutSteps() const;
  // A rollout: the robot's model and limits from this cycle's state, steered as the
  // pursuit tracker steers (steerTowards, at its lookahead) along `points` (points[0] the
  // robot, one step apart), waiting `delay` cycles first, at the profile's speeds, for
  // rolloutSteps() cycles. Each cycle costs its time (step_cost x a step's cells), the
  // map's cost at its middle and end at its time layer, and the clearance cost; then the
  // rest of `cells` (the path's, from the map centre) from the cell nearest to where the
  // rollout ended, reached by a straight run whose cells are paid too, as pathCost scores
  // cells past the horizon. Stops early in the goal's
  // cell. `trace` (if given) gets the position after each cycle, `first` the first
  // cycle's command.
  double rollout(std::span<const Vec2> points, const std::vector<Cell>& cells, int delay,
                 const Profile& profile, std::vector<Vec2>* trace = nullptr,
                 VelocityCommand* first = nullptr, double bound = INFINITY) const;
  // The plan's choice among the cheapest paths and the profiles, and the escape arcs;
  // fills out.path and out.command and leaves the chosen path in polyline_. Returns its
  // population index (an arc's: the path its rest follows).
  std::size_t chooseDriven(const PlanningProblem& problem, Plan& out);
  // Generations run by the last plan() (it stops early at the deadline or a stall).
  int generationsRun() const { return generations_run_; }
  // Restarts made by the last plan().
  int restartsRun() const { return restarts_run_; }

 private:
  // The static field it asks for: at half the map's cells, its clearance known as far
  // as the map's costs reach.
  StaticFieldSpec fieldSpec(const PlanningProblem& problem) const;
  void ensureBuffers();
  void setExplorationEnds(const PlanningProblem& problem);
  void buildPolyline(const Individual& best, const PlanningProblem& problem);
  double segmentCost(Cell a, Cell b, double arc0, double& arc_out);
  int mutateDelay(int delay);
  // A random path's wait: none, or (3 times in 10) up to max_wait steps.
  int randomDelay();
  // A path's cost: the map's space-time cost with its waits, plus, for a robot that
  // turns at a limited rate, the whole steps it needs to turn to the path's first move
  // (turnDelay), as waits: the cells come that much later.
  double score(const std::vector<Cell>& cells, int delay) const;
  int turnDelay(const std::vector<Cell>& cells) const;
  void randomPath(Cell end, std::vector<Cell>& out);
  void curvePath(Cell end, Vec2 ctrl, std::vector<Cell>& out);
  // The cells of a path of the previous cycle (world points), continued from the
  // robot's new position to the border.
  bool seedFrom(const std::vector<Vec2>& previous, std::vector<Cell>& out);
  // Once the goal is within params_.approach_steps, replaces `path` (the plan) by the
  // fewest safe steps to it (finalApproach) when that arrives no later; true if so.
  bool finalSteps(const PlanningProblem& problem, const Deadline& until,
                  std::vector<Vec2>& path) const;
  // The exact searches' settings (finalSteps, skipWaits): the safety filter's margin and sigmas.
  ApproachParams approachParams() const;
  // The safety filter's settings, from the GA's.
  SafetyParams safetyParams() const;
  // Driven plans: this cycle's robot, and the moving obstacles a rollout may come near.
  void setDriveState(const PlanningProblem& problem);
  // The cost of being at p, k cycles ahead, among the moving obstacles: obstacle_cost
  // inside each predicted disc (grown as on the map), and the clearance cost.
  double movingCost(Vec2 p, double k) const;
  // Driven plans' candidates: the cheapest paths at every profile, then the escape arcs
  // (GaParams::drive_arcs) at full and half speed; `best` keeps the cheapest rollout.
  struct DriveChoice {
    double cost = INFINITY;
    int path = 0;              // population index: the path, or the one an arc's rest follows
    std::size_t profile = 0;   // into profiles()
    int arc = -1;              // -1: the path itself
    double arc_heading = 0.0;  // where the arcs start (arcHeading of the cheapest path)
  };
  void rollPaths(const PlanningProblem& problem, int paths, DriveChoice& best);
  void rollArcs(const PlanningProblem& problem, DriveChoice& best);
  // Escape arc `arc` into arc_points_, from the robot a step apart, starting at heading h.
  void arcPoints(const PlanningProblem& problem, std::size_t arc, double h);
  double arcHeading(const PlanningProblem& problem) const;
  // The square of the distance from an obstacle's predicted centre beyond which
  // movingCost charges nothing for it over a horizon of `horizon` seconds (Near::reach2).
  double reachSquared(double radii, const AxisCovariance& c, double horizon) const;
  // A plan that starts by waiting: the fewest safe steps (shortenWaits) to where it is
  // params_.skip_waits moves after its waits, when they get there sooner; true if `path`
  // changed.
  bool skipWaits(const PlanningProblem& problem, const Deadline& until, std::vector<Vec2>& path);
  void rememberRunnersUp(std::size_t best_index);
  // Where findFirstCut stopped on a partner (the cut it found is in cuts_), so that
  // findAllCuts on the same pair, with no markPath between, goes on from there instead
  // of scanning the partner again.
  struct CutScan {
    std::size_t j = 0, p = 0, q = 0;  // where it stopped; the shared prefix and suffix
    bool diagonal_done = false;       // the cut found was the move's, not the cell's
  };
  // select()'s two ends: 5.3, A mutated (its mutant replaces it only when better), and
  // 5.4, A and B crossed and the children mutated, the three best of four kept. `step`
  // holds what select() found, `found` where its scan found B's first cut; `it` is the
  // iteration (for taboo).
  Step mutationStep(int a, Step step);
  Step crossoverStep(int a, int b, const CutScan& found, int it, Step step);
  // Evolution (steps 4 and 5, generation after generation) until the cap, a stall or
  // `until`, with restarts; appends each generation's stats to `history`.
  void evolve(const Deadline& until, std::vector<GenerationStats>& history);
  // The initial population (step 2), path by path into pop_[filled..]: admit() keeps
  // the path in pop_[filled] with this wait when it is new; seedWarmStart() the last
  // cycle's best, its mutants and its runners-up; seedCurves() the chord, the way down
  // the static field, bent seeds to both sides and random 3-point curves, until full.
  bool admit(int& filled, int delay);
  void seedWarmStart(int& filled);
  void seedCurves(int& filled);
  // The population's min and mean cost.
  GenerationStats populationStats() const;
  void removeLoops(std::vector<Cell>& path);
  int nextStamp();
  // Cut points against the last path marked: markPath(a), then for each partner b
  // findFirstCut (to know that one exists: it alone in cuts_, true) or findAllCuts (every
  // cut into cuts_: from the start, or on from where findFirstCut stopped on this b).
  void markPath(const std::vector<Cell>& a);
  bool findFirstCut(const std::vector<Cell>& a, const std::vector<Cell>& b, CutScan& stopped);
  void findAllCuts(const std::vector<Cell>& a, const std::vector<Cell>& b);
  void findAllCuts(const std::vector<Cell>& a, const std::vector<Cell>& b, const CutScan& stopped);
  // The three's parts: cuts_ emptied and b's shared prefix and suffix with a into scan
  // (false when no cut can give two new paths: too short, or the same path); the scan of
  // b from j0 (its cell check skipped when skip_cell), to the first cut or to every one.
  enum class CutsWanted { kFirst, kAll };
  bool startCutScan(const std::vector<Cell>& a, const std::vector<Cell>& b, CutScan& scan);
  bool scanCuts(const std::vector<Cell>& a, const std::vector<Cell>& b, std::size_t j0,
                bool skip_cell, CutsWanted wanted, CutScan& scan);
  bool crossAtCuts(const std::vector<Cell>& a, const std::vector<Cell>& b, std::vector<Cell>& c1,
                   std::vector<Cell>& c2);
  // True when (cells, delay) with this hash is already path of the population other
  // than `skip` (and, below `filled`, only the first `filled` paths count).
  bool isDuplicate(const std::vector<Cell>& cells, int delay, std::uint64_t hash, int skip = -1,
                   int filled = -1) const;
  std::size_t maxLength() const { return static_cast<std::size_t>(6 * map_.size()); }
  Vec2 clampToMap(Vec2 p) const;

  GaParams params_;
  Rng rng_;
  LocalMap map_;
  StaticField field_;  // the static map's clearance and way round, rebuilt only when it changes
  std::vector<Individual> pop_;
  std::vector<int> order_;
  std::vector<Cell> child_[2], mutant_, scratch_;
  std::vector<Vec2> polyline_;
  std::vector<Vec2> repair_;
  std::vector<double> prefix_cost_, prefix_arc_;  // along the best path, for smoothing
  std::vector<Cut> cuts_;
  // Per cell: the stamp of the last marked path through it and its index there; per
  // 2 x 2 block (by its low corner), the same for a diagonal move across it, and which
  // diagonal (+1: low-left to high-right, -1: the other). Stamp and index side by side:
  // every check reads both, so one load of a pair instead of two arrays.
  struct CellStamp {
    int id = 0, index = 0;
  };
  struct DiagStamp {
    int id = 0, index = 0, kind = 0;
  };
  std::vector<CellStamp> stamp_;
  std::vector<DiagStamp> diag_;
  int stamp_id_ = 0;
  int marked_ = 0;                 // the stamp of the path markPath marked last
  std::vector<double> sort_cost_;  // pop_[i].cost, dense, for the insertion sort
  int generations_run_ = 0;
  // Warm start: the previous best path, in world coordinates.
  std::vector<Vec2> previous_;
  int previous_delay_ = 0;
  // The last cycle's best cost (a restart's trigger); infinite before the first cycle.
  double previous_cost_ = INFINITY;
  // Restarts in the last plan() call.
  int restarts_run_ = 0;
  // This cycle's heading and the turn a step can make (rad; 0: turning costs nothing).
  double heading_ = 0.0;
  double turn_per_step_ = 0.0;
  // The next best paths of the previous cycle (world points of their cells) and waits.
  std::vector<std::vector<Vec2>> runners_up_;
  std::vector<int> runners_up_delay_;
  int runners_up_count_ = 0;
  int buffer_size_ = -1;
  // Driven plans: this cycle's robot.
  struct DriveState {
    bool on = false;
    Steering steer;
    RobotPose pose;
    VelocityCommand velocity;
    double step = 1.0;  // max_speed x dt, world units
    int resting = 0;    // consecutive cycles it began at rest
  } drive_;
  // The moving obstacles a rollout may come near this cycle.
  struct Near {
    std::size_t index = 0;  // into the problem's obstacles (LocalMap::predictedAt)
    Vec2 position, velocity;
    double speed = 0.0;  // |velocity|
    double radii = 0.0;  // the obstacle's radius and the robot's
    AxisCovariance covariance;
    // The square of a distance from its predicted centre beyond which no rollout point
    // pays for it at any time of the horizon (its disc grown the most, and the clearance
    // band; with a relative slack of 1e-9, so the skip never differs from the exact test).
    double reach2 = 0.0;
  };
  std::vector<Near> near_;
  std::vector<Vec2> drive_points_, arc_points_, trace_;
  ExplorationMemory explore_;
};

}  // namespace gaplan
