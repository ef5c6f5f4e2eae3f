// Python bindings: gaplan.run, gaplan.Planner (one planning cycle from arrays),
// gaplan.load_scenario, gaplan.gen. Dicts go through Python's json module so they
// are exactly what `gaplan run --json` and the scenario files hold.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "gaplan/gaplan.hpp"
#include "gaplan/render/recorder.hpp"

namespace py = pybind11;

namespace gaplan {
namespace {

py::object jsonLoads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }
std::string jsonDumps(const py::handle& o) { return py::module_::import("json").attr("dumps")(o).cast<std::string>(); }

// A scenario from a file path (str or os.PathLike) or a dict in the file's format.
Scenario scenarioFrom(const py::object& src) {
  LoadedScenario l;
  if (py::isinstance<py::dict>(src)) {
    l = parseScenario(jsonDumps(src), "<dict>");
  } else {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(src));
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
    if (py::isinstance<py::bool_>(v)) p.value = v.cast<bool>();
    else if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) p.value = v.cast<double>();
    else if (py::isinstance<py::str>(v)) p.value = v.cast<std::string>();
    else throw py::type_error("params: " + p.key + " must be a number, a bool or a str");
    out.push_back(std::move(p));
  }
  return out;
}

py::dict run(const py::object& src, const py::object& planner, const py::object& seed, const py::object& params) {
  Scenario s = scenarioFrom(src);
  if (!planner.is_none()) {
    const auto name = planner.cast<std::string>();
    if (name != s.planner.name) {
      s.planner.name = name;
      s.planner.params.clear();  // as `gaplan run --planner`: the file's parameters are its own planner's
    }
  }
  if (!seed.is_none()) s.planner.seed = seed.cast<std::uint64_t>();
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

// Reads an (n, 2) array (or an empty sequence) of numbers.
std::vector<Vec2> points(const py::object& o, const char* what) {
  std::vector<Vec2> out;
  if (o.is_none()) return out;
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
  if (!a) throw py::type_error(std::string(what) + ": must be an array of [x, y] rows");
  if (a.size() == 0) return out;
  if (a.ndim() != 2 || a.shape(1) != 2) throw py::value_error(std::string(what) + ": must have shape (n, 2)");
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) out.push_back({r(i, 0), r(i, 1)});
  return out;
}

Vec2 point(const py::object& o, const char* what) {
  const auto v = o.cast<std::vector<double>>();
  if (v.size() != 2) throw py::value_error(std::string(what) + ": must be [x, y]");
  return {v[0], v[1]};
}

class PyPlanner {
 public:
  PyPlanner(const std::string& name, const py::object& params, std::uint64_t seed, const py::object& scenario) {
    if (!scenario.is_none()) scenario_ = scenarioFrom(scenario);
    scenario_.planner.name = name;
    scenario_.planner.seed = seed;
    scenario_.planner.params = paramsFrom(params);
    MadePlanner made = makePlanner(name, scenario_.planner.params, scenario_);
    if (!made.planner) throw py::value_error("planner: " + made.error);
    planner_ = std::move(made.planner);
    planner_->reset(seed);
  }

  std::string name() const { return std::string(planner_->name()); }
  void reset(std::uint64_t seed) { planner_->reset(seed); }

  py::dict plan(const py::object& robot, const py::object& goal, const py::object& positions,
                const py::object& velocities, const py::object& radii, double robot_radius, double max_speed,
                double time_step, double sensor_range, const py::object& bounds, double time, const py::object& ids) {
    const std::vector<Vec2> pos = points(positions, "positions"), vel = points(velocities, "velocities");
    std::vector<double> rad;
    if (!radii.is_none()) {
      auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(radii);
      if (!a) throw py::type_error("radii: must be an array of numbers");
      if (a.size() == 1 && pos.size() != 1) {
        rad.assign(pos.size(), *a.data());  // one radius for all
      } else {
        rad.assign(a.data(), a.data() + a.size());
      }
    }
    if (vel.size() != pos.size()) throw py::value_error("velocities: must have as many rows as positions");
    if (rad.size() != pos.size()) throw py::value_error("radii: must have one value per position (or one for all)");
    std::vector<std::int64_t> id;
    if (!ids.is_none()) id = ids.cast<std::vector<std::int64_t>>();
    if (!id.empty() && id.size() != pos.size()) throw py::value_error("ids: must have one value per position");
    if (!(max_speed > 0) || !(time_step > 0) || !(sensor_range > 0) || !(robot_radius >= 0))
      throw py::value_error("max_speed, time_step and sensor_range must be > 0 and robot_radius >= 0");

    obstacles_.clear();
    for (std::size_t i = 0; i < pos.size(); ++i) {
      if (!(rad[i] > 0)) throw py::value_error("radii: must be > 0");
      obstacles_.push_back({id.empty() ? static_cast<std::int64_t>(i) : id[i], pos[i], vel[i], rad[i]});
    }
    PlanningProblem pr;
    pr.time = time;
    pr.robot = point(robot, "robot");
    pr.robot_radius = robot_radius;
    pr.max_speed = max_speed;
    pr.time_step = time_step;
    pr.sensor_range = sensor_range;
    if (!bounds.is_none()) {
      const auto b = bounds.cast<std::vector<py::object>>();
      if (b.size() != 2) throw py::value_error("bounds: must be ((xmin, ymin), (xmax, ymax))");
      pr.bounds.min = point(b[0], "bounds");
      pr.bounds.max = point(b[1], "bounds");
    }
    pr.goal.knowledge = GoalKnowledge::kPosition;
    pr.goal.position = point(goal, "goal");
    pr.obstacles = obstacles_;
    bool ok = false;
    {
      py::gil_scoped_release release;
      ok = planner_->plan(pr, plan_);
    }
    py::array_t<double> path({static_cast<py::ssize_t>(plan_.path.size()), static_cast<py::ssize_t>(2)});
    auto w = path.mutable_unchecked<2>();
    for (std::size_t i = 0; i < plan_.path.size(); ++i) {
      w(static_cast<py::ssize_t>(i), 0) = plan_.path[i].x;
      w(static_cast<py::ssize_t>(i), 1) = plan_.path[i].y;
    }
    py::list history;
    for (const auto& g : plan_.history) history.append(py::make_tuple(g.min, g.mean));
    const Vec2 next = plan_.path.size() > 1 ? plan_.path[1] : pr.robot;
    py::dict out;
    out["ok"] = ok;
    out["path"] = path;
    out["next"] = py::make_tuple(next.x, next.y);
    out["cost"] = plan_.cost;
    out["history"] = history;
    return out;
  }

  // Layer 0 of the last cycle's cost map as an (S, S) array indexed [y, x], or None.
  py::object localMap() const {
    const LocalMap* m = planner_->localMap();
    if (!m || m->size() == 0) return py::none();
    const MapSnapshot s = snapshotOf(*m, 0);
    py::array_t<float> a({static_cast<py::ssize_t>(s.size), static_cast<py::ssize_t>(s.size)});
    std::copy(s.cost.begin(), s.cost.end(), a.mutable_data());
    py::dict out;
    out["cost"] = a;
    out["origin"] = py::make_tuple(s.origin.x, s.origin.y);
    out["resolution"] = s.resolution;
    return out;
  }

 private:
  Scenario scenario_;  // outlives planner_ (the oracle reads it)
  std::unique_ptr<Planner> planner_;
  Plan plan_;
  std::vector<ObservedObstacle> obstacles_;
};

}  // namespace
}  // namespace gaplan

PYBIND11_MODULE(gaplan, m) {
  using namespace gaplan;
  using namespace pybind11::literals;
  m.doc() = "gaplan: a genetic-algorithm local planner among moving disc obstacles";
  m.attr("__version__") = std::string(version());
  m.def("run", &run, "scenario"_a, "planner"_a = py::none(), "seed"_a = py::none(), "params"_a = py::none(),
        "Drives a scenario (file path or dict in the gaplan-scenario/1 format) to the end and returns the\n"
        "dict `gaplan run --json` prints. planner, seed: default the scenario's (\"ga\" and 1 unless it\n"
        "says otherwise); params: planner parameters added to the file's.");
  m.def("load_scenario", [](const py::object& src) { return jsonLoads(scenarioToJson(scenarioFrom(src))); },
        "scenario"_a, "Reads and checks a scenario (path or dict); returns it as a dict with every default filled in.");
  m.def("gen", [](int obstacles, std::uint64_t seed, int run) { return jsonLoads(scenarioToJson(table1Scenario(obstacles, seed, run))); },
        "obstacles"_a = 80, "seed"_a = 1, "run"_a = 0, "The scenario `gaplan gen` prints, as a dict.");
  m.def("planners", &plannerNames, "The planner names gaplan knows.");
  py::class_<PyPlanner>(m, "Planner",
                        "One planner, planning one cycle at a time from your own loop (no simulator).")
      .def(py::init<const std::string&, const py::object&, std::uint64_t, const py::object&>(), "name"_a = "ga",
           "params"_a = py::none(), "seed"_a = 1, "scenario"_a = py::none())
      .def_property_readonly("name", &PyPlanner::name)
      .def("reset", &PyPlanner::reset, "seed"_a, "Forgets earlier cycles and reseeds.")
      .def("plan", &PyPlanner::plan, "robot"_a, "goal"_a, "positions"_a = py::none(), "velocities"_a = py::none(),
           "radii"_a = py::none(), py::kw_only(), "robot_radius"_a = 0.0, "max_speed"_a = 1.0, "time_step"_a = 1.0,
           "sensor_range"_a = 15.0, "bounds"_a = py::none(), "time"_a = 0.0, "ids"_a = py::none(),
           "Plans one cycle. positions, velocities: (n, 2); radii: (n,) or one value. Returns a dict with ok,\n"
           "path ((k, 2) array, path[0] is the robot), next (where to drive this cycle), cost and history\n"
           "(per-generation (min, mean) for the GA).")
      .def("local_map", &PyPlanner::localMap, "The last cycle's cost map (dict: cost [y, x], origin, resolution) or None.");
}
