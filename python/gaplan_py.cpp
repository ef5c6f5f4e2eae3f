// Python bindings: gaplan.run, gaplan.Planner (one planning cycle from your own loop),
// gaplan.load_scenario, gaplan.gen, the crowd window behind gaplan.crowd_window; the robot,
// its map and its laser in robot_py.cpp. Dicts go through Python's json module so they are
// exactly what `gaplan run --json` and the scenario files hold.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gaplan/gaplan.hpp"
#include "gaplan/planning/problem_check.hpp"
#include "gaplan/render/recorder.hpp"
#include "py_args.hpp"
#include "robot_py.hpp"

namespace py = pybind11;

namespace gaplan {
namespace {

using namespace py_args;

py::object jsonLoads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}
std::string jsonDumps(const py::handle& o) {
  return py::module_::import("json").attr("dumps")(o).cast<std::string>();
}

// A scenario from a file path (str or os.PathLike) or a dict in the file's format.
Scenario scenarioFrom(const py::object& src) {
  LoadedScenario l;
  if (py::isinstance<py::dict>(src)) {
    l = parseScenario(jsonDumps(src), "<dict>");
  } else {
    // os.fspath gives str or bytes; str(bytes) would be "b'...'", not the path.
    const py::object fs = py::module_::import("os").attr("fspath")(src);
    const std::string path =
        py::isinstance<py::bytes>(fs) ? fs.cast<std::string>() : py::str(fs).cast<std::string>();
    // The C library would read up to the NUL: another file than the one named.
    if (path.find('\0') != std::string::npos)
      throw py::value_error("scenario: the path contains a NUL character");
    l = loadScenario(path);
  }
  if (!l.scenario) throw py::value_error(l.error);
  return std::move(*l.scenario);
}

ParamSet paramsFrom(const py::object& params) {
  ParamSet out;
  if (params.is_none()) return out;
  for (const auto& [k, v] : params.cast<py::dict>()) {
    Param p{py::str(k), {}};
    if (py::isinstance<py::bool_>(v))
      p.value = v.cast<bool>();
    else if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) {
      const double d = v.cast<double>();
      if (!std::isfinite(d))
        throw py::value_error("params: " + p.key + " must be finite");  // as in files
      p.value = d;
    } else if (py::isinstance<py::str>(v))
      p.value = v.cast<std::string>();
    else
      throw py::type_error("params: " + p.key + " must be a number, a bool or a str");
    out.push_back(std::move(p));
  }
  return out;
}

// A seed as in files: an int in [0, 2^63 - 1] (pybind11's own cast says only "Unable to cast").
std::uint64_t seedFrom(const py::object& seed) {
  if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed))
    throw py::type_error("seed: must be an int");
  const py::int_ lo(0), hi(std::numeric_limits<std::int64_t>::max());
  if (seed < lo || seed > hi) throw py::value_error("seed: must be in [0, 9223372036854775807]");
  return seed.cast<std::uint64_t>();
}

py::dict run(const py::object& src, const py::object& planner, const py::object& seed,
             const py::object& params) {
  Scenario s = scenarioFrom(src);
  if (!planner.is_none()) {
    const auto name = planner.cast<std::string>();
    if (name != s.planner.name) {
      s.planner.name = name;
      s.planner.params
          .clear();  // as `gaplan run --planner`: the file's parameters are its own planner's
    }
  }
  if (!seed.is_none()) s.planner.seed = seedFrom(seed);
  for (auto& p : paramsFrom(params)) s.planner.params.push_back(std::move(p));
  MadePlanner made = makePlanner(s.planner.name, s.planner.params, s);
  if (!made.planner) throw py::value_error("planner: " + made.error);
  RunResult r;
  {
    py::gil_scoped_release release;
    r = simulate(s, *made.planner);
  }
  return jsonLoads(runResultToJson(s, s.planner.name, r));
}

// validateProblem's field names in the words of Planner.plan's arguments:
// "obstacles[3].radius: ..." -> "radii[3]: ...".
std::string inArgumentNames(std::string e) {
  if (e.rfind("obstacles[", 0) == 0) {
    const auto close = e.find(']');
    const std::string index = e.substr(9, close - 8);  // "[3]"
    for (auto [field, arg] :
         {std::pair{".position", "positions"}, {".velocity", "velocities"}, {".radius", "radii"}})
      if (e.compare(close + 1, std::string_view(field).size(), field) == 0)
        return arg + index + e.substr(close + 1 + std::string_view(field).size());
    return e;
  }
  for (auto [field, arg] :
       {std::pair{"goal.position", "goal"}, {"bounds.min", "bounds"}, {"bounds.max", "bounds"}})
    if (e.rfind(field, 0) == 0) return arg + e.substr(std::string_view(field).size());
  return e;
}

// A window of a recorded pedestrian file as a scenario dict, as `gaplan import-tracks` writes
// it. `path` is the file (python/gaplan/__init__.py finds a scene's file in the data folder);
// robot: ((sx, sy), (gx, gy)) or None (crossing against the flow); frame_seconds: None for a
// file of the ETH / UCY set, whose clock is known.
py::object crowdWindow(const std::string& path, double from, double to, const py::object& robot,
                       const py::object& frame_seconds) {
  RecordingClock clock;
  if (!frame_seconds.is_none()) {
    clock.frame_seconds = numberAt(frame_seconds, "frame_seconds");
  } else if (auto known = knownClock(path)) {
    clock = *known;
  } else {
    throw py::value_error(path + ": unknown recording; give frame_seconds");
  }
  if (auto e = clock.validate(); !e.empty()) throw py::value_error("frame_seconds: " + e);
  LoadedRecording loaded = loadRecording(path, clock);
  if (!loaded.recording) throw py::value_error(loaded.error);
  CrowdWindow w;
  w.from = from;
  w.to = to;
  if (!robot.is_none()) {
    if (!isSequence(robot) || py::len(robot) != 2)
      throw py::value_error("robot: must be ((sx, sy), (gx, gy))");
    const auto r = robot.cast<py::sequence>();
    w.start = point(r[0], "robot start");
    w.goal = point(r[1], "robot goal");
  }
  if (auto e = validateWindow(*loaded.recording, w); !e.empty())
    throw py::value_error(path + ": " + e);
  return jsonLoads(scenarioToJson(crowdScenario(*loaded.recording, w)));
}

// The obstacles of Planner.plan's arrays: positions, velocities (n, 2), radii (n,) or
// one for all, ids (n,) or None (0, 1, ...).
std::vector<ObservedObstacle> obstaclesFrom(const py::object& positions,
                                            const py::object& velocities, const py::object& radii,
                                            const py::object& ids) {
  const std::vector<Vec2> pos = points(positions, "positions"),
                          vel = points(velocities, "velocities");
  std::vector<double> rad;
  if (!radii.is_none() && (isSequence(radii) || !haveNumpy())) {
    if (isSequence(radii)) {
      for (const auto& v : radii)
        rad.push_back(numberAt(v, "radii[" + std::to_string(rad.size()) + "]"));
    } else {
      rad.push_back(numberAt(radii, "radii"));
    }
    if (rad.size() == 1 && pos.size() != 1) rad.assign(pos.size(), rad[0]);  // one radius for all
  } else if (!radii.is_none()) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(radii);
    if (!a) throw py::type_error("radii: must be an array of numbers");
    if (a.size() == 1 && pos.size() != 1) {
      rad.assign(pos.size(), *a.data());  // one radius for all
    } else {
      rad.assign(a.data(), a.data() + a.size());
    }
  }
  if (vel.size() != pos.size())
    throw py::value_error("velocities: must have as many rows as positions");
  if (rad.size() != pos.size())
    throw py::value_error("radii: must have one value per position (or one for all)");
  std::vector<std::int64_t> id;
  if (!ids.is_none()) {
    try {
      id = ids.cast<std::vector<std::int64_t>>();
    } catch (const py::cast_error&) {
      throw py::type_error("ids: must be a sequence of ints");
    }
  }
  if (!id.empty() && id.size() != pos.size())
    throw py::value_error("ids: must have one value per position");
  std::vector<ObservedObstacle> obstacles(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i)
    obstacles[i] = {id.empty() ? static_cast<std::int64_t>(i) : id[i], pos[i], vel[i], rad[i]};
  return obstacles;
}

// One planner behind a mutex: Python threads may share a Planner (plan() runs with
// the GIL released). The mutex is only ever taken, and held, with the GIL released,
// so a thread waiting for it never holds the GIL another needs to finish.
class PyPlanner {
 public:
  PyPlanner(const std::string& name, const py::object& params, std::uint64_t seed,
            const py::object& scenario) {
    if (!scenario.is_none()) scenario_ = scenarioFrom(scenario);
    scenario_.planner.name = name;
    scenario_.planner.seed = seed;
    scenario_.planner.params = paramsFrom(params);
    MadePlanner made;
    {
      py::gil_scoped_release release;  // the oracle precomputes a whole scenario
      made = makePlanner(name, scenario_.planner.params, scenario_);
    }
    if (!made.planner) throw py::value_error("planner: " + made.error);
    planner_ = std::move(made.planner);
    planner_->reset(seed);
  }

  std::string name() const { return std::string(planner_->name()); }  // fixed at construction

  void reset(std::uint64_t seed) {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(mutex_);
    planner_->reset(seed);
  }

  py::dict plan(const py::object& robot, const py::object& goal, const py::object& positions,
                const py::object& velocities, const py::object& radii,
                const py::object& robot_radius, const py::object& max_speed, double time_step,
                const py::object& sensor_range, const py::object& bounds, const py::object& time,
                const py::object& ids, const py::object& static_map, const py::object& perception) {
    // Everything is read into locals with the GIL held; nothing shared is touched.
    PlanningProblem pr;
    const bool has_robot = py::isinstance<PyRobot>(robot);
    if (has_robot) {
      // The Robot says all of these; a second value could only disagree with it.
      for (auto [arg, name] : {std::pair{&robot_radius, "robot_radius"},
                               {&max_speed, "max_speed"},
                               {&sensor_range, "sensor_range"}})
        if (!arg->is_none())
          throw py::value_error(std::string(name) + ": the Robot has it; leave " + name + " out");
      pr = robot.cast<const PyRobot&>().problem();
    } else {
      pr.robot = point(robot, "robot");
      pr.robot_radius = robot_radius.is_none() ? 0.0 : numberAt(robot_radius, "robot_radius");
      pr.max_speed = max_speed.is_none() ? 1.0 : numberAt(max_speed, "max_speed");
      pr.sensor_range = sensor_range.is_none() ? 15.0 : numberAt(sensor_range, "sensor_range");
    }
    pr.time_step = time_step;

    std::shared_ptr<const StaticMap> statics;
    if (!static_map.is_none()) {
      if (!py::isinstance<PyStaticMap>(static_map))
        throw py::type_error("static_map: must be a gaplan.StaticMap or None");
      statics = static_map.cast<const PyStaticMap&>().map;
    }
    const PyLaserPerception* laser = nullptr;
    if (!perception.is_none()) {
      if (!py::isinstance<PyLaserPerception>(perception))
        throw py::type_error("perception: must be a gaplan.LaserPerception or None");
      laser = &perception.cast<const PyLaserPerception&>();
      if (!laser->time())
        throw py::value_error("perception: it has no scan yet; call its update() first");
      if (!positions.is_none() || !velocities.is_none() || !radii.is_none() || !ids.is_none())
        throw py::value_error(
            "positions: the perception gives the obstacles; leave positions, velocities, radii "
            "and ids out");
    }
    pr.time = time.is_none() ? (laser ? *laser->time() : 0.0) : numberAt(time, "time");
    if (laser && pr.time < *laser->time())
      throw py::value_error(fmt::format(
          "time: must not be before the perception's last scan (got {}, the scan is at {})",
          pr.time, *laser->time()));

    std::vector<ObservedObstacle> obstacles;
    std::vector<Vec2> static_points;
    if (laser) {
      const auto seen = laser->perception().obstacles();
      const auto pts = laser->perception().staticPoints();
      obstacles.assign(seen.begin(), seen.end());
      static_points.assign(pts.begin(), pts.end());
    } else {
      obstacles = obstaclesFrom(positions, velocities, radii, ids);
    }

    if (!bounds.is_none()) {
      if (py::isinstance<py::str>(bounds) || !py::isinstance<py::sequence>(bounds) ||
          py::len(bounds) != 2)
        throw py::value_error("bounds: must be ((xmin, ymin), (xmax, ymax))");
      const auto b = bounds.cast<py::sequence>();
      pr.bounds.min = point(b[0], "bounds");
      pr.bounds.max = point(b[1], "bounds");
    } else if (statics) {
      const OccupancyGrid& g = statics->grid;  // the map's extent
      pr.bounds.min = g.origin;
      pr.bounds.max = g.origin + Vec2{g.width * g.resolution, g.height * g.resolution};
    }
    pr.goal.knowledge = GoalKnowledge::kPosition;
    pr.goal.position = point(goal, "goal");
    if (has_robot) {
      const double tol = robot.cast<const PyRobot&>().spec.goal_tolerance;
      pr.goal.tolerance = tol >= 0 ? tol : 0.5 * pr.step();  // as a scenario's default
    }
    pr.obstacles = obstacles;
    pr.static_points = static_points;
    pr.statics = statics.get();
    if (std::string e = validateProblem(pr); !e.empty())
      throw py::value_error(inArgumentNames(std::move(e)));

    bool ok = false;
    std::vector<Vec2> path_points;
    std::vector<GenerationStats> stats;
    double cost = 0.0;
    VelocityCommand command;
    {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(mutex_);
      ok = planner_->plan(pr, plan_);
      // Planners know a map by its address (StaticField::matches) and keep its field
      // through cycles without a map: kept alive until the next map, no later map can
      // take the address of this one and be mistaken for it.
      if (statics) last_map_ = statics;
      path_points = plan_.path;  // copied out under the lock: the next call reuses plan_
      stats = plan_.history;
      cost = plan_.cost;
      // As the simulator drives it: the plan's command (or the shared tracker's along the
      // path), within the limits from the velocity the robot had.
      const VelocityCommand wanted = plan_.command ? *plan_.command : trackPath(pr, plan_.path);
      command = clampCommand(pr.model, pr.max_speed, pr.limits, pr.velocity, wanted, pr.time_step);
    }
    py::list history;
    for (const auto& g : stats) history.append(py::make_tuple(g.min, g.mean));
    const Vec2 next = path_points.size() > 1 ? path_points[1] : pr.robot;
    py::dict out;
    out["ok"] = ok;
    out["path"] = pointsOut(path_points);
    out["next"] = py::make_tuple(next.x, next.y);
    out["command"] = pr.model == RobotModel::kUnicycle
                         ? py::make_tuple(command.v, command.w)
                         : py::make_tuple(command.velocity.x, command.velocity.y);
    out["cost"] = cost;
    out["history"] = history;
    return out;
  }

  // Layer 0 of the last cycle's cost map as an (S, S) array indexed [y, x], or None.
  py::object localMap() {
    MapSnapshot s;
    {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(mutex_);
      const LocalMap* m = planner_->localMap();
      if (m && m->size() > 0) s = snapshotOf(*m, 0);
    }
    if (s.size == 0) return py::none();
    py::dict out;
    if (haveNumpy()) {
      py::array_t<float> a({static_cast<py::ssize_t>(s.size), static_cast<py::ssize_t>(s.size)});
      std::copy(s.cost.begin(), s.cost.end(), a.mutable_data());
      out["cost"] = a;
    } else {
      py::list rows;  // [y][x], as the array is indexed
      for (int y = 0; y < s.size; ++y) {
        py::list row;
        for (int x = 0; x < s.size; ++x)
          row.append(s.cost[static_cast<std::size_t>(y * s.size + x)]);
        rows.append(row);
      }
      out["cost"] = rows;
    }
    out["origin"] = py::make_tuple(s.origin.x, s.origin.y);
    out["resolution"] = s.resolution;
    return out;
  }

 private:
  Scenario scenario_;  // outlives planner_ (the oracle reads it)
  std::unique_ptr<Planner> planner_;
  std::mutex mutex_;  // guards planner_'s state, plan_ and last_map_
  Plan plan_;
  std::shared_ptr<const StaticMap> last_map_;  // the last cycle's map
};

}  // namespace
}  // namespace gaplan

// The extension is gaplan._gaplan; python/gaplan/__init__.py re-exports it (a package, so
// its type stubs and py.typed install with it, PEP 561).
PYBIND11_MODULE(_gaplan, m) {
  using namespace gaplan;
  using namespace pybind11::literals;
  m.doc() = "gaplan: a genetic-algorithm local planner among moving disc obstacles";
  // pybind11 2.10 imports numpy lazily inside a function-local static (npy_api::get). The
  // import lets other threads take the GIL, and one of them that reaches the same static
  // then waits on its guard holding the GIL the importer needs: a deadlock of threads
  // planning at once when numpy was not imported yet. So it runs here, once, at import.
  try {
    py::detail::npy_api::get();
    (void)py::dtype::of<double>();
    (void)py::dtype::of<float>();
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;
    // Without numpy the module still works: plan() and local_map() take and give lists.
  }
  m.attr("__version__") = std::string(version());
  m.def("run", &run, "scenario"_a, "planner"_a = py::none(), "seed"_a = py::none(),
        "params"_a = py::none(),
        "Drives a scenario (file path or dict in the gaplan-scenario/1 format) to the end and "
        "returns the\n"
        "dict `gaplan run --json` prints. planner, seed: default the scenario's (\"ga\" and 1 "
        "unless it\n"
        "says otherwise); params: planner parameters added to the file's.");
  m.def(
      "load_scenario",
      [](const py::object& src) { return jsonLoads(scenarioToJson(scenarioFrom(src))); },
      "scenario"_a,
      "Reads and checks a scenario (path or dict); returns it as a dict with every default filled "
      "in.");
  m.def(
      "gen",
      [](int obstacles, std::uint64_t seed, int run) {
        if (obstacles < 0) throw py::value_error("obstacles: must be >= 0");
        return jsonLoads(scenarioToJson(table1Scenario(obstacles, seed, run)));
      },
      "obstacles"_a = 80, "seed"_a = 1, "run"_a = 0,
      "The scenario `gaplan gen` prints, as a dict.");
  m.def("planners", &plannerNames, "The planner names gaplan knows.");
  bindRobot(m);
  m.def("_crowd_window", &crowdWindow, "path"_a, "t0"_a, "t1"_a, "robot"_a = py::none(),
        "frame_seconds"_a = py::none(),
        "A window of the pedestrian file at path as a scenario dict (gaplan.crowd_window finds "
        "the file).");

  py::class_<PyPlanner>(
      m, "Planner", "One planner, planning one cycle at a time from your own loop (no simulator).")
      .def(py::init<const std::string&, const py::object&, std::uint64_t, const py::object&>(),
           "name"_a = "ga", "params"_a = py::none(), "seed"_a = 1, "scenario"_a = py::none())
      .def_property_readonly("name", &PyPlanner::name)
      .def("reset", &PyPlanner::reset, "seed"_a, "Forgets earlier cycles and reseeds.")
      .def("plan", &PyPlanner::plan, "robot"_a, "goal"_a, "positions"_a = py::none(),
           "velocities"_a = py::none(), "radii"_a = py::none(), py::kw_only(),
           "robot_radius"_a = py::none(), "max_speed"_a = py::none(), "time_step"_a = 1.0,
           "sensor_range"_a = py::none(), "bounds"_a = py::none(), "time"_a = py::none(),
           "ids"_a = py::none(), "static_map"_a = py::none(), "perception"_a = py::none(),
           "Plans one cycle. robot: a gaplan.Robot (model, limits, pose, velocity), or [x, y] "
           "of a holonomic\n"
           "robot with robot_radius (0), max_speed (1) and sensor_range (15). Obstacles: "
           "positions,\n"
           "velocities (n, 2) and radii (n,) or one value, or perception (a "
           "gaplan.LaserPerception).\n"
           "static_map: a gaplan.StaticMap (bounds default to its extent). Returns a dict with "
           "ok, command\n"
           "((v, w) for a unicycle, (vx, vy) for a holonomic robot), path ((k, 2), path[0] is "
           "the robot),\n"
           "next (path[1]), cost and history (per-generation (min, mean) for the GA).")
      .def("local_map", &PyPlanner::localMap,
           "The last cycle's cost map (dict: cost [y, x], origin, resolution) or None.");
}
