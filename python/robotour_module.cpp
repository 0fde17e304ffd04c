// The Python module `robotour` (docs/python.md): every function is one call of the library API
// (include/robotour/robotour.hpp) with numpy arrays in and out; long calls release the GIL, and
// errors arrive as robotour.Error carrying the command line's message and exit code (.code).
#include <pybind11/eigen.h>
#include <pybind11/eval.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <variant>

#include "robotour/robotour.hpp"

namespace py = pybind11;
namespace api = robotour::api;

namespace {

// Python's own exception classes, defined in the module: Error(message, code) and
// Interrupted, which is also a KeyboardInterrupt, so Ctrl-C in a long call ends like Ctrl-C.
constexpr const char* kExceptionClasses = R"(
class Error(Exception):
    """A robotour error: str(e) is the command line's message, e.code its exit code
    (2 bad input, 3 infeasible, 4 interrupted, 1 internal)."""
    def __init__(self, message, code=1):
        super().__init__(message)
        self.code = code

class Interrupted(Error, KeyboardInterrupt):
    """A long call stopped by SIGINT/SIGTERM (exit code 4); finished work is cached."""
)";

api::TransferSettings transfer_settings(const py::kwargs& kwargs) {
  api::TransferSettings s;
  for (const auto& [key, value] : kwargs) {
    const std::string k = py::cast<std::string>(key);
    if (value.is_none()) continue;
    if (k == "grid") s.grid = py::cast<int>(value);
    else if (k == "optimize_path") s.optimize_path = py::cast<bool>(value);
    else if (k == "straight_only") s.optimize_path = !py::cast<bool>(value);
    else if (k == "starts") s.starts = py::cast<int>(value);
    else if (k == "check_factor") s.check_factor = py::cast<int>(value);
    else if (k == "tolerance") s.tolerance = py::cast<double>(value);
    else if (k == "max_iterations") s.max_iterations = py::cast<int>(value);
    else if (k == "optimizer") s.optimizer = py::cast<std::string>(value);
    else if (k == "start_tolerance") s.start_tolerance = py::cast<double>(value);
    else if (k == "same_basin_distance") s.same_basin_distance = py::cast<double>(value);
    else
      throw api::Error(api::kBadInput, "robotour: error: argument: " + k +
                                           ": unknown transfer setting; expected grid, straight_only, optimize_path, "
                                           "starts, check_factor, tolerance, max_iterations, optimizer, "
                                           "start_tolerance or same_basin_distance");
  }
  return s;
}

// A list of Plane / (point, normal[, clearance]).
std::vector<api::Plane> planes_of(const py::object& planes) {
  std::vector<api::Plane> out;
  for (const py::handle item : planes) {
    if (py::isinstance<api::Plane>(item)) {
      out.push_back(py::cast<api::Plane>(item));
      continue;
    }
    const py::tuple t = py::tuple(py::reinterpret_borrow<py::object>(item));
    api::Plane p;
    p.point = t[0].cast<Eigen::Vector3d>();
    p.normal = t[1].cast<Eigen::Vector3d>();
    if (t.size() > 2) p.clearance = t[2].cast<double>();
    out.push_back(p);
  }
  return out;
}

// obstacles=: None, an Obstacles, or a list of planes (planes_of).
api::Obstacles obstacles_of(const py::object& obstacles) {
  if (obstacles.is_none()) return api::Obstacles();
  if (py::isinstance<api::Obstacles>(obstacles)) return py::cast<api::Obstacles>(obstacles);
  return api::Obstacles(planes_of(obstacles));
}

// collision=: None (off unless a solid turns it on), True (on, the job file's defaults), or a
// dict of a job file's collision: keys.
std::optional<api::CollisionSettings> collision_of(const py::object& collision) {
  if (collision.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(collision)) {
    if (py::cast<bool>(collision)) return api::CollisionSettings{};
    return std::nullopt;
  }
  api::CollisionSettings c;
  for (const auto& [key, value] : py::cast<py::dict>(collision)) {
    const std::string k = py::cast<std::string>(key);
    if (k == "self") c.self = py::cast<bool>(value);
    else if (k == "clearance_m") c.clearance_m = py::cast<double>(value);
    else if (k == "detour_samples") c.detour_samples = py::cast<int>(value);
    else if (k == "allow") c.allow = py::cast<std::vector<std::pair<std::string, std::string>>>(value);
    else
      throw api::Error(api::kBadInput, "robotour: error: argument: collision." + k +
                                           ": unknown key '" + k + "' (expected one of: self, clearance_m, allow, detour_samples)");
  }
  return c;
}

Eigen::Vector3d tool_offset_of(const py::object& tool) {
  if (tool.is_none()) return Eigen::Vector3d::Zero();
  if (py::isinstance<py::float_>(tool) || py::isinstance<py::int_>(tool))
    return Eigen::Vector3d(0.0, 0.0, py::cast<double>(tool));  // a length along the flange z axis, as robot.tool's length_m
  return py::cast<Eigen::Vector3d>(tool);
}

std::vector<Eigen::VectorXd> rows_of(const Eigen::MatrixXd& m) {
  std::vector<Eigen::VectorXd> rows;
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.emplace_back(m.row(i).transpose());
  return rows;
}

py::dict sequence_dict(const api::SequenceResult& r) {
  py::dict d;
  d["order"] = r.order;
  d["nodes"] = r.nodes;
  d["cost"] = r.cost;
  d["stop_reason"] = r.stop_reason;
  d["generations"] = r.generations;
  d["seconds"] = r.seconds;
  return d;
}

api::SequenceOptions sequence_options(std::optional<std::vector<int>> clusters, bool closed, int start,
                                      std::uint64_t seed, std::optional<double> time_limit,
                                      std::optional<int> generations, std::optional<int> stall_generations, int threads,
                                      bool progress) {
  api::SequenceOptions o;
  if (clusters) o.clusters = *clusters;
  o.closed = closed;
  o.start = start;
  o.seed = seed;
  o.time_limit = time_limit;
  o.generations = generations;
  o.stall_generations = stall_generations;
  o.threads = threads;
  o.progress = progress;
  o.handle_signals = true;
  return o;
}

// A keyword taken out of `kwargs` (the rest are transfer settings); None: unset.
std::optional<py::object> take(py::kwargs& kwargs, const char* key) {
  if (!kwargs.contains(key)) return std::nullopt;
  py::object v = kwargs[key];
  PyDict_DelItemString(kwargs.ptr(), key);
  if (v.is_none()) return std::nullopt;
  return v;
}

// transfer's refine_grid= and refine_knots= (RefineSettings).
api::RefineSettings refine_settings(py::kwargs& kwargs) {
  api::RefineSettings r;
  if (auto v = take(kwargs, "refine_grid")) r.grid = v->cast<int>();
  if (auto v = take(kwargs, "refine_knots")) r.knots = v->cast<int>();
  return r;
}

// A GA keyword's value as PlanSettings::ga holds it: a Python int exactly (beyond both integer
// types: as a number, which the key's bounds then refuse in the job file's words), or a float.
api::GaValue ga_value(const py::object& v, const std::string& key) {
  // Any integer type (numpy's too, through __index__), but not a bool.
  const bool integer = !PyBool_Check(v.ptr()) && PyIndex_Check(v.ptr());
  if (integer) {
    const py::int_ n = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
    if (!n) throw py::error_already_set();
    int overflow = 0;
    const long long i = PyLong_AsLongLongAndOverflow(n.ptr(), &overflow);
    if (overflow == 0) return i;
    if (overflow > 0) {
      const unsigned long long u = PyLong_AsUnsignedLongLong(n.ptr());
      if (!PyErr_Occurred()) return static_cast<std::uint64_t>(u);
      PyErr_Clear();
    }
    return n.cast<double>();
  }
  if (PyFloat_Check(v.ptr())) return v.cast<double>();
  throw api::Error(api::kBadInput, "robotour: error: argument: " + key + ": expected a number, found " +
                                       py::repr(v).cast<std::string>());
}

// plan_tour's keywords: the tour's settings by name (PlanSettings), the rest transfer settings.
api::PlanSettings plan_settings(py::kwargs kwargs) {
  api::PlanSettings s;
  const auto take = [&](const char* key) { return ::take(kwargs, key); };
  if (auto v = take("name")) s.name = v->cast<std::string>();
  if (auto v = take("closed")) s.closed = v->cast<bool>();
  if (auto v = take("start")) s.start = v->cast<int>();
  if (auto v = take("start_home")) s.start_home = v->cast<bool>();
  if (auto v = take("ik")) s.ik = py::isinstance<py::str>(*v) ? std::vector<std::string>{v->cast<std::string>()}
                                                               : v->cast<std::vector<std::string>>();
  if (auto v = take("normals")) {
    const Eigen::MatrixXd n = v->cast<Eigen::MatrixXd>();
    for (Eigen::Index i = 0; i < n.rows(); ++i) s.normals.emplace_back(n.row(i).transpose());
  }
  if (auto v = take("normal")) s.normal = v->cast<Eigen::Vector3d>();
  if (auto v = take("tool_rotation")) {
    // As the job file's task.tool_rotation: the angles (a list), or {step_deg, min_deg, max_deg}.
    if (py::isinstance<py::dict>(*v)) {
      for (const auto& [key, value] : v->cast<py::dict>()) {
        const std::string k = py::cast<std::string>(key);
        if (k == "step_deg") s.tool_rotation_step_deg = value.cast<double>();
        else if (k == "min_deg") s.tool_rotation_min_deg = value.cast<double>();
        else if (k == "max_deg") s.tool_rotation_max_deg = value.cast<double>();
        else if (k == "angles_deg") s.tool_rotation_deg = value.cast<std::vector<double>>();
        else
          throw api::Error(api::kBadInput, "robotour: error: argument: tool_rotation: unknown key '" + k +
                                               "' (expected one of: step_deg, angles_deg, min_deg, max_deg)");
      }
    } else {
      s.tool_rotation_deg = v->cast<std::vector<double>>();
    }
  }
  if (auto v = take("standoff_m")) s.standoff_m = v->cast<double>();
  if (auto v = take("plane_tolerance")) s.plane_tolerance = v->cast<double>();
  if (auto v = take("matrix")) s.matrix = v->cast<std::string>();
  if (auto v = take("candidates")) s.candidates = v->cast<int>();
  if (auto v = take("refine_grid")) s.refine_grid = v->cast<int>();
  if (auto v = take("refine_knots")) s.refine_knots = v->cast<int>();
  for (const std::string& key : api::PlanSettings::ga_keys())
    if (auto v = take(key.c_str())) s.ga[key] = ga_value(*v, key);
  if (auto v = take("threads")) s.threads = v->cast<int>();
  if (auto v = take("progress")) s.progress = v->cast<bool>();
  s.transfer = transfer_settings(kwargs);
  s.handle_signals = true;
  return s;
}

}  // namespace

PYBIND11_MODULE(robotour, m) {
  m.doc() = "Minimum-time transfers and tours for industrial robot arms (docs/python.md)";
  py::exec(kExceptionClasses, m.attr("__dict__"));
  // Kept for the interpreter's lifetime (never destroyed after it has finalised).
  static const auto* error_class = new py::object(m.attr("Error"));
  static const auto* interrupted_class = new py::object(m.attr("Interrupted"));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const api::Error& e) {
      const py::object& cls = e.code() == api::kInterrupted ? *interrupted_class : *error_class;
      const py::object exc = cls(e.what(), e.code());
      PyErr_SetObject(cls.ptr(), exc.ptr());
    }
  });

  py::class_<api::Robot>(m, "Robot", "A robot model: a preset, a URDF chain or a job's robot")
      .def(py::init<const std::string&>(), py::arg("preset"))
      .def_static(
          "from_urdf",
          [](const std::string& path, const std::string& base_link, const std::string& tip_link, const py::object& tool,
             const std::vector<std::string>& joints, double tool_radius) {
            return api::Robot::from_urdf(path, base_link, tip_link, tool_offset_of(tool), joints, tool_radius);
          },
          py::arg("path"), py::arg("base_link") = "", py::arg("tip_link") = "", py::arg("tool") = py::none(),
          py::arg("joints") = std::vector<std::string>{}, py::arg("tool_radius") = 0.0,
          "tool: a length along the flange z axis (m) or an offset [x, y, z] in the flange frame; joints: the moving "
          "joints, base to tip (default: the first three revolute ones); tool_radius: > 0 makes the tool a collision "
          "cylinder in a robot cell (robot.tool.radius_m)")
      .def_static("from_job", &api::Robot::from_job, py::arg("job_path"))
      .def_static("presets", &api::Robot::presets)
      .def_property_readonly("name", &api::Robot::name)
      .def_property_readonly("dof", &api::Robot::dof)
      .def_property_readonly("joint_names", &api::Robot::joint_names)
      .def_property_readonly("torque_limits", &api::Robot::torque_limits)
      .def_property_readonly("velocity_limits", &api::Robot::velocity_limits)
      .def_property_readonly("lower", &api::Robot::lower)
      .def_property_readonly("upper", &api::Robot::upper)
      .def("fk", &api::Robot::fk, py::arg("q"), "The tool tip of configuration q (world frame, m)")
      .def("flange_rotation", &api::Robot::flange_rotation, py::arg("q"))
      .def(
          "ik",
          [](const api::Robot& r, const Eigen::Vector3d& tip, const std::optional<Eigen::Matrix3d>& rotation) {
            const std::vector<api::IkSolution> s = rotation ? r.ik(tip, *rotation) : r.ik(tip);
            py::list out;
            for (const api::IkSolution& x : s) out.append(py::make_tuple(x.branch, x.q));
            return out;
          },
          py::arg("tip"), py::arg("flange_rotation") = py::none(),
          "[(branch, q)] of every IK branch reaching tip (and, six-axis, the flange rotation)")
      .def("inverse_dynamics", &api::Robot::inverse_dynamics, py::arg("q"), py::arg("qd"), py::arg("qdd"))
      .def("gravity_torques", &api::Robot::gravity_torques, py::arg("q"))
      .def("mass_matrix", &api::Robot::mass_matrix, py::arg("q"))
      .def("__repr__", [](const api::Robot& r) { return "<robotour.Robot '" + r.name() + "', " + std::to_string(r.dof()) + " joints>"; });

  py::class_<api::Plane>(m, "Plane", "Keeps the tool tip on the side opposite to normal, clearance away")
      .def(py::init([](const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double clearance) {
             return api::Plane{point, normal, clearance};
           }),
           py::arg("point"), py::arg("normal"), py::arg("clearance") = 0.0)
      .def_readonly("point", &api::Plane::point)
      .def_readonly("normal", &api::Plane::normal)
      .def_readonly("clearance", &api::Plane::clearance);

  const auto zero = Eigen::Vector3d::Zero().eval();
  py::class_<api::Box>(m, "Box", "A solid box obstacle: edge lengths size (m), centred on its pose xyz, rpy")
      .def(py::init([](const Eigen::Vector3d& size, const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
             return api::Box{size, xyz, rpy};
           }),
           py::arg("size"), py::arg("xyz") = zero, py::arg("rpy") = zero)
      .def_readonly("size", &api::Box::size)
      .def_readonly("xyz", &api::Box::xyz)
      .def_readonly("rpy", &api::Box::rpy);
  py::class_<api::Cylinder>(m, "Cylinder", "A solid cylinder obstacle: radius, length along its local z (m), centred")
      .def(py::init([](double radius, double length, const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
             return api::Cylinder{radius, length, xyz, rpy};
           }),
           py::arg("radius"), py::arg("length"), py::arg("xyz") = zero, py::arg("rpy") = zero)
      .def_readonly("radius", &api::Cylinder::radius)
      .def_readonly("length", &api::Cylinder::length)
      .def_readonly("xyz", &api::Cylinder::xyz)
      .def_readonly("rpy", &api::Cylinder::rpy);
  py::class_<api::Sphere>(m, "Sphere", "A solid sphere obstacle: radius (m) about its pose xyz")
      .def(py::init([](double radius, const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
             return api::Sphere{radius, xyz, rpy};
           }),
           py::arg("radius"), py::arg("xyz") = zero, py::arg("rpy") = zero)
      .def_readonly("radius", &api::Sphere::radius)
      .def_readonly("xyz", &api::Sphere::xyz)
      .def_readonly("rpy", &api::Sphere::rpy);
  py::class_<api::Mesh>(m, "Mesh", "A solid STL mesh obstacle: the file, its vertices scaled by scale, at pose xyz, rpy")
      .def(py::init([](const std::string& file, const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy, double scale) {
             return api::Mesh{file, scale, xyz, rpy};
           }),
           py::arg("file"), py::arg("xyz") = zero, py::arg("rpy") = zero, py::arg("scale") = 1.0)
      .def_readonly("file", &api::Mesh::file)
      .def_readonly("scale", &api::Mesh::scale)
      .def_readonly("xyz", &api::Mesh::xyz)
      .def_readonly("rpy", &api::Mesh::rpy);

  py::class_<api::Obstacles>(m, "Obstacles", "Planes, a job's whole robot cell, or a robot cell from values")
      .def(py::init([](const std::vector<api::Plane>& planes) { return api::Obstacles(planes); }), py::arg("planes"))
      .def_static("from_job", &api::Obstacles::from_job, py::arg("job_path"))
      .def_static(
          "cell",
          [](const api::Robot& robot, const py::object& planes, const std::vector<api::Solid>& solids,
             const py::object& collision) {
            return api::Obstacles::cell(robot, planes_of(planes), solids, collision_of(collision));
          },
          py::arg("robot"), py::arg("planes") = py::list(), py::arg("solids") = std::vector<api::Solid>{},
          py::arg("collision") = py::none(),
          "A robot cell from values, as a job file's obstacles: and collision: sections: planes (Plane or (point, "
          "normal[, clearance])), solids (Box, Cylinder, Sphere, Mesh) and collision (None: on when a solid is given; "
          "True: on with the defaults; a dict of self, clearance_m, allow, detour_samples), for this robot only")
      .def_property_readonly("planes", &api::Obstacles::planes)
      .def_property_readonly("checks_collision", &api::Obstacles::checks_collision);

  py::class_<api::Trajectory>(m, "Trajectory", "A sampled trajectory: one row per sample")
      .def_readonly("t", &api::Trajectory::t)
      .def_readonly("q", &api::Trajectory::q)
      .def_readonly("qd", &api::Trajectory::qd)
      .def_readonly("qdd", &api::Trajectory::qdd)
      .def_readonly("tau", &api::Trajectory::tau)
      .def_readonly("tip", &api::Trajectory::tip)
      .def_readonly("segment", &api::Trajectory::segment, "A tour's: the transfer of each sample (one transfer's: empty)");

  py::class_<api::Transfer>(m, "Transfer", "One solved, verified transfer")
      .def_readonly("time", &api::Transfer::time)
      .def_readonly("straight_time", &api::Transfer::straight_time)
      .def_readonly("slopes", &api::Transfer::slopes)
      .def_readonly("via", &api::Transfer::via)
      .def_readonly("via_slopes", &api::Transfer::via_slopes)
      .def_readonly("status", &api::Transfer::status)
      .def_readonly("message", &api::Transfer::message)
      .def_readonly("iterations", &api::Transfer::iterations)
      .def_readonly("evaluations", &api::Transfer::evaluations)
      .def_readonly("solve_seconds", &api::Transfer::solve_seconds)
      .def_readonly("path_length", &api::Transfer::path_length)
      .def_readonly("angular_travel", &api::Transfer::angular_travel)
      .def_readonly("alpha", &api::Transfer::alpha)
      .def_readonly("max_torque_ratio", &api::Transfer::max_torque_ratio)
      .def_readonly("max_velocity_ratio", &api::Transfer::max_velocity_ratio)
      .def_readonly("grid", &api::Transfer::grid)
      .def_readonly("check_factor", &api::Transfer::check_factor)
      .def_readonly("interior_knots", &api::Transfer::interior_knots,
                    "0: the cubic (slopes: its end slopes); k > 0: the B-spline with k interior knots")
      .def_property_readonly(
          "refined",
          [](const api::Transfer& t) { return t.refined ? std::optional<api::Transfer>(*t.refined) : std::nullopt; },
          "With refine_grid=: the transfer re-timed as tour refinement does (None without)")
      .def_readonly("kept", &api::Transfer::kept,
                    "A refined transfer: the sharp grid (or the richer path) verified faster and was kept")
      .def_readonly("qa", &api::Transfer::qa)
      .def_readonly("qb", &api::Transfer::qb)
      .def_property_readonly("feasible", &api::Transfer::feasible)
      .def("sample", &api::Transfer::sample, py::arg("rate") = 500.0, py::call_guard<py::gil_scoped_release>(),
           "The verified trajectory at rate Hz: t, q, qd, qdd, tau, tip")
      .def("__repr__", [](const api::Transfer& t) {
        return "<robotour.Transfer " + t.status + ", time " + py::repr(py::float_(t.time)).cast<std::string>() + " s>";
      });

  py::class_<api::Cache>(m, "Cache", "The transfer cache (HDF5), shared with robotour matrix/run")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("entries", &api::Cache::entries);

  m.def(
      "transfer",
      [](const api::Robot& robot, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, const py::object& obstacles,
         py::kwargs settings) {
        const api::Obstacles o = obstacles_of(obstacles);
        const api::RefineSettings r = refine_settings(settings);
        const api::TransferSettings s = transfer_settings(settings);
        py::gil_scoped_release release;
        return api::solve_transfer(robot, qa, qb, o, s, r);
      },
      py::arg("robot"), py::arg("qa"), py::arg("qb"), py::arg("obstacles") = py::none(),
      "The minimum-time transfer qa → qb; settings (grid=, straight_only=, optimizer=, ...) default to the CLI's; "
      "refine_grid= (and refine_knots=) also re-time it as tour refinement does (.refined)");

  m.def(
      "solve_matrix",
      [](const api::Robot& robot, const Eigen::MatrixXd& configurations, const py::object& obstacles,
         std::optional<std::vector<int>> clusters, int threads, const py::object& cache, bool progress,
         const py::kwargs& settings) {
        const api::Obstacles o = obstacles_of(obstacles);
        const api::TransferSettings s = transfer_settings(settings);
        std::optional<api::Cache> own_cache;  // a path: opened for this call
        api::MatrixOptions options;
        if (clusters) options.clusters = *clusters;
        options.threads = threads;
        options.progress = progress;
        options.handle_signals = true;
        if (py::isinstance<api::Cache>(cache))
          options.cache = &py::cast<api::Cache&>(cache);
        else if (!cache.is_none()) {
          const std::string path = py::cast<std::string>(cache);
          py::gil_scoped_release release;
          own_cache.emplace(path);
          options.cache = &*own_cache;
        }
        const std::vector<Eigen::VectorXd> rows = rows_of(configurations);
        py::gil_scoped_release release;
        return api::solve_matrix(robot, rows, o, s, options).time;
      },
      py::arg("robot"), py::arg("configurations"), py::arg("obstacles") = py::none(), py::arg("clusters") = py::none(),
      py::arg("threads") = 0, py::arg("cache") = py::none(), py::arg("progress") = false,
      "The time matrix of every transfer between the rows of configurations (0 on the diagonal, inf infeasible)");

  m.def(
      "sequence",
      [](const py::object& cost, const std::optional<std::vector<std::tuple<int, int, double>>>& arcs,
         std::optional<std::vector<int>> clusters, bool closed, int start, std::uint64_t seed,
         std::optional<double> time_limit, std::optional<int> generations, std::optional<int> stall_generations,
         int threads, bool progress) {
        const api::SequenceOptions o = sequence_options(clusters, closed, start, seed, time_limit, generations,
                                                        stall_generations, threads, progress);
        api::SequenceResult r;
        if (arcs) {  // sequence(n, arcs): the sparse form
          const int n = cost.cast<int>();
          py::gil_scoped_release release;
          r = api::sequence(n, *arcs, o);
        } else {
          const Eigen::MatrixXd matrix = cost.cast<Eigen::MatrixXd>();
          py::gil_scoped_release release;
          r = api::sequence(matrix, o);
        }
        return sequence_dict(r);
      },
      py::arg("cost"), py::arg("arcs") = py::none(), py::arg("clusters") = py::none(), py::arg("closed") = true,
      py::arg("start") = -1, py::arg("seed") = 1, py::arg("time_limit") = py::none(),
      py::arg("generations") = py::none(), py::arg("stall_generations") = py::none(), py::arg("threads") = 0,
      py::arg("progress") = false,
      "The best tour: sequence(matrix) over a dense cost matrix (inf: forbidden arc), or sequence(n, arcs) over n "
      "nodes and the listed arcs [(from, to, cost)] (every other arc forbidden). Returns {order, nodes, cost, "
      "stop_reason, generations, seconds}");

  m.def(
      "read_tsplib",
      [](const std::string& path) {
        const api::TsplibProblem p = api::read_tsplib(path);
        py::dict d;
        d["name"] = p.name;
        d["type"] = p.type;
        d["cost"] = p.cost;
        d["clusters"] = p.clusters;
        return d;
      },
      py::arg("path"), "A TSPLIB/GTSPLIB instance as robotour tsp reads it: {name, type, cost, clusters}");

  py::class_<api::Tour>(m, "Tour", "One tour, timed on the plan's verified transfers")
      .def_readonly("method", &api::Tour::method)
      .def_readonly("order", &api::Tour::order, "points in visiting order, 0-based")
      .def_readonly("configurations", &api::Tour::configurations, "the configuration at each position")
      .def_readonly("transfer_times", &api::Tour::transfer_times)
      .def_readonly("time", &api::Tour::time)
      .def_readonly("path_length", &api::Tour::path_length)
      .def_readonly("angular_travel", &api::Tour::angular_travel)
      .def("__repr__", [](const api::Tour& t) {
        return "<robotour.Tour " + t.method + ", " + std::to_string(t.order.size()) + " points, time " +
               py::repr(py::float_(t.time)).cast<std::string>() + " s>";
      });

  py::class_<api::Plan>(m, "Plan", "The min_time tour and the two baselines over one verified transfer matrix")
      .def_readonly("min_time", &api::Plan::min_time)
      .def_readonly("min_distance", &api::Plan::min_distance)
      .def_readonly("min_angle", &api::Plan::min_angle)
      .def_property_readonly("configurations",
                             [](const api::Plan& p) {
                               Eigen::MatrixXd q(static_cast<Eigen::Index>(p.configurations.size()),
                                                 p.configurations.empty() ? 0 : p.configurations.front().size());
                               for (std::size_t i = 0; i < p.configurations.size(); ++i)
                                 q.row(static_cast<Eigen::Index>(i)) = p.configurations[i].transpose();
                               return q;
                             },
                             "one row per configuration (the tours' nodes)")
      .def_readonly("point_of", &api::Plan::point_of)
      .def_readonly("branch", &api::Plan::branch)
      .def_readonly("points", &api::Plan::points)
      .def_readonly("sparse", &api::Plan::sparse)
      .def_readonly("transfers", &api::Plan::transfers)
      .def_readonly("solved", &api::Plan::solved)
      .def_readonly("from_cache", &api::Plan::from_cache)
      .def_readonly("infeasible", &api::Plan::infeasible)
      .def_readonly("stop_reason", &api::Plan::stop_reason)
      .def_readonly("generations", &api::Plan::generations)
      .def_readonly("lower_bound", &api::Plan::lower_bound)
      .def_readonly("seconds", &api::Plan::seconds)
      .def("tour", &api::Plan::tour, py::arg("method"), py::return_value_policy::reference_internal)
      .def("holds", &api::Plan::holds, py::arg("a"), py::arg("b"))
      .def("transfer", &api::Plan::transfer, py::arg("a"), py::arg("b"), "The plan's transfer a → b (sampleable)")
      .def("time_matrix", &api::Plan::time_matrix,
           "time[a, b] s: 0 on the diagonal, inf infeasible or within one point, nan not held (sparse)")
      .def(
          "sample",
          [](const api::Plan& p, const py::object& tour, double rate) {
            const api::Tour t = py::isinstance<py::str>(tour) ? p.tour(tour.cast<std::string>()) : tour.cast<api::Tour>();
            py::gil_scoped_release release;
            return p.sample(t, rate);
          },
          py::arg("tour") = "min_time", py::arg("rate") = 500.0,
          "A tour's (or a method name's) verified trajectory, its transfers back to back")
      .def(
          "export",
          [](const api::Plan& p, const std::string& format, const py::object& path, const std::string& tour,
             std::optional<double> rate) {
            const std::string file = py::str(path).cast<std::string>();  // a str or a pathlib.Path
            py::gil_scoped_release release;
            return p.export_tour(format, file, tour, rate);
          },
          py::arg("format"), py::arg("path"), py::arg("tour") = "min_time", py::arg("rate") = py::none(),
          "Writes a tour for a robot controller as a job's output.export does: format ros2, urscript or csv, at rate "
          "Hz (None: 500, urscript the UR controller's rate); returns the path")
      .def("__repr__", [](const api::Plan& p) {
        return "<robotour.Plan " + std::to_string(p.points.size()) + " points, min_time " +
               py::repr(py::float_(p.min_time.time)).cast<std::string>() + " s>";
      });

  m.def(
      "plan_tour",
      [](const api::Robot& robot, const py::object& points, const py::object& configurations,
         std::optional<std::vector<int>> clusters, const py::object& obstacles, const py::object& cache,
         const py::kwargs& kwargs) {
        if (points.is_none() == configurations.is_none())
          throw api::Error(api::kBadInput, "robotour: error: argument: points: give either points or configurations");
        const api::Obstacles o = obstacles_of(obstacles);
        api::PlanSettings s = plan_settings(kwargs);
        std::optional<api::Cache> own_cache;  // a path: opened for this call
        api::Cache* c = nullptr;
        if (py::isinstance<api::Cache>(cache))
          c = &py::cast<api::Cache&>(cache);
        else if (!cache.is_none()) {
          const std::string path = py::cast<std::string>(cache);
          py::gil_scoped_release release;
          own_cache.emplace(path);
          c = &*own_cache;
        }
        if (!points.is_none()) {
          const Eigen::MatrixXd p = points.cast<Eigen::MatrixXd>();
          // As a points CSV: x, y, z, or x, y, z, nx, ny, nz with the surface normal.
          if (p.cols() != 3 && p.cols() != 6)
            throw api::Error(api::kBadInput, "robotour: error: argument: points: expected one row (x, y, z) or (x, y, z, "
                                             "nx, ny, nz) per point");
          if (p.cols() == 6 && !s.normals.empty())
            throw api::Error(api::kBadInput, "robotour: error: argument: normals: the points carry their normals "
                                             "(nx, ny, nz columns); give them there or as normals=, not both");
          std::vector<Eigen::Vector3d> rows;
          for (Eigen::Index i = 0; i < p.rows(); ++i) {
            rows.emplace_back(p.block<1, 3>(i, 0).transpose());
            if (p.cols() == 6) s.normals.emplace_back(p.block<1, 3>(i, 3).transpose());
          }
          py::gil_scoped_release release;
          return api::plan_tour(robot, rows, o, s, c);
        }
        const std::vector<Eigen::VectorXd> rows = rows_of(configurations.cast<Eigen::MatrixXd>());
        const std::vector<int> ids = clusters.value_or(std::vector<int>{});
        py::gil_scoped_release release;
        return api::plan_tour(robot, rows, ids, o, s, c);
      },
      py::arg("robot"), py::arg("points") = py::none(), py::kw_only(), py::arg("configurations") = py::none(),
      py::arg("clusters") = py::none(), py::arg("obstacles") = py::none(), py::arg("cache") = py::none(),
      "The tours over task points (rows x, y, z or x, y, z, nx, ny, nz; or configurations=, clusters=): the job "
      "file's task/sequence keys and the transfer settings as keywords (closed=, start=, ik=, normal=, standoff_m=, "
      "matrix=, seed=, grid=, ...), their defaults the job file's");

  m.def(
      "run",
      [](const std::string& job_path, std::optional<int> threads, std::optional<std::string> out,
         std::optional<std::string> cache, std::optional<std::uint64_t> seed, const std::string& stage, bool progress) {
        api::RunOptions o;
        o.stage = stage;
        o.threads = threads;
        o.out = out;
        o.cache = cache;
        o.seed = seed;
        o.progress = progress;
        api::RunSummary s;
        {
          py::gil_scoped_release release;
          s = api::run_job(job_path, o);
        }
        if (s.summary_json.empty()) {
          py::dict d;
          d["out_dir"] = s.out_dir;
          return py::object(d);
        }
        return py::module_::import("json").attr("loads")(s.summary_json);
      },
      py::arg("job_path"), py::arg("threads") = py::none(), py::arg("out") = py::none(), py::arg("cache") = py::none(),
      py::arg("seed") = py::none(), py::arg("stage") = "run", py::arg("progress") = false,
      "The whole job as robotour run (or matrix, sequence): summary.json's content as a dict");

  m.def("set_log_level", &api::set_log_level, py::arg("level"),
        "The engine's log lines on stdout (the CLI's --log-level): trace, debug, info (default), warn, error, "
        "critical or off");
}
