// Strict job file parsing (yaml-cpp) into JobConfig, and its YAML rendering for `validate`.
// Every error is an InputError(file, "key.path (line L)", "expected ..., found ...").
#include "io/job_file.hpp"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "io/input_error.hpp"
#include "io/points_csv.hpp"
#include "io/stl_reader.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/tour/ga/ga_fields.hpp"
#include "solvers/transfer/transfer_fields.hpp"

namespace robotour {

namespace {

// Shortest text that reads back as the same double.
std::string exact_text(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// A plane normal shorter than this is a zero vector written with rounding: no direction to keep.
constexpr double kMinPlaneNormalLength = 1e-12;

// A direction within this of length 1 is already unit and kept bit for bit (normalising it again
// could change its last bit, and a described job would then not read back identical).
constexpr double kUnitLengthTolerance = 4 * std::numeric_limits<double>::epsilon();

}  // namespace

std::string tool_angle_problem(double angle, const std::string& text, const std::vector<double>& earlier) {
  if (!(angle >= -360.0 && angle <= 360.0)) return "expected an angle in [-360, 360] degrees, found " + text;
  for (double seen : earlier)
    if (std::abs(std::remainder(angle - seen, 360.0)) < 1e-9)
      return "the rotation " + text + "° is listed twice (angles a whole turn apart are one)";
  return {};
}

std::string integer_range_problem(long long value, long long min, long long max, const std::string& text) {
  if (value < min) return "expected an integer >= " + std::to_string(min) + ", found " + text;
  if (value > max) return "expected an integer <= " + std::to_string(max) + ", found " + text;
  return {};
}

std::string point_count_problem(std::size_t points) {
  if (points < static_cast<std::size_t>(kMinTaskPoints))
    return "expected at least " + std::to_string(kMinTaskPoints) + " points, found " + std::to_string(points);
  return {};
}

std::string distinct_points_problem(const std::vector<Vec3>& points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      if ((points[i] - points[j]).norm() < kDuplicatePointDistance)
        return "points " + std::to_string(i) + " and " + std::to_string(j) +
               " (0-based) coincide; every task point must be distinct";
  return {};
}

std::string start_point_problem(long long index, std::size_t points, const std::string& text) {
  if (index < 0 || index >= static_cast<long long>(points))
    return "expected a 0-based point index in [0, " + std::to_string(points - 1) + "], found " + text;
  return {};
}

std::string ik_branch_problem(const std::string& name, const std::vector<std::string>& earlier) {
  if (std::find(kIkBranchNames.begin(), kIkBranchNames.end(), name) == kIkBranchNames.end())
    return "expected all or a branch name (front_up, front_down, back_up, back_down), found '" + name + "'";
  if (std::find(earlier.begin(), earlier.end(), name) != earlier.end()) return "branch '" + name + "' is listed twice";
  return {};
}

std::string plane_tolerance_problem(double tolerance, const std::string& text) {
  if (std::string p = nonnegative_problem(tolerance, text); !p.empty()) return p;
  if (!(tolerance <= kMaxPlaneTolerance))
    return "expected a distance <= " + exact_text(kMaxPlaneTolerance) +
           " m (a larger one would move task points visibly; fix the points instead), found " + text;
  return {};
}

std::string standoff_problem(double standoff, const std::string& text) {
  if (std::string p = nonnegative_problem(standoff, text); !p.empty()) return p;
  if (!(standoff <= kMaxStandoff))
    return "expected a standoff <= " + exact_text(kMaxStandoff) + " m (a larger one is a unit mistake), found " + text;
  return {};
}

std::string tool_angle_count_problem(std::size_t count, const std::string& found) {
  if (count == 0 || count > static_cast<std::size_t>(kMaxToolRotations))
    return "expected a list of 1 to " + std::to_string(kMaxToolRotations) + " angles in degrees, found " + found;
  return {};
}

std::string tool_step_problem(double step_deg, const std::string& text) {
  if (!(step_deg > 0)) return "expected a number > 0, found " + text;
  if (!(step_deg <= 360.0)) return "expected a step <= 360 degrees, found " + text;
  return {};
}

std::string tool_range_problem(double min_deg, double max_deg) {
  if (!(min_deg <= max_deg) || !(max_deg - min_deg <= 360.0))
    return "expected min_deg <= max_deg at most a whole turn (360°) apart, found [" + exact_text(min_deg) + ", " +
           exact_text(max_deg) + "]";
  return {};
}

std::string tool_step_count_problem(const ToolRotation& rotation) {
  const std::size_t count = rotation.angles().size();
  if (count > static_cast<std::size_t>(kMaxToolRotations))
    return "expected at most " + std::to_string(kMaxToolRotations) + " rotations, found " + std::to_string(count) +
           " (raise step_deg)";
  return {};
}

std::string refine_grid_problem(long long refine_grid, int grid, const std::string& grid_key, const std::string& text) {
  const std::string range = integer_range_problem(refine_grid, 0, kMaxRefineGrid, text);
  if (!range.empty()) return range;
  if (refine_grid != 0 && refine_grid <= grid)
    return "expected 0 (off) or a grid finer than " + grid_key + " (" + std::to_string(grid) + "), found " + text;
  return {};
}

std::string refine_knots_problem(long long knots, int refine_grid, bool collision, const std::string& refine_grid_key,
                                 const std::string& text) {
  const std::string range = integer_range_problem(knots, 0, kMaxInteriorKnots, text);
  if (!range.empty() || knots == 0) return range;
  if (refine_grid == 0) return "expected 0: the richer path is part of tour refinement (" + refine_grid_key + ")";
  if (refine_grid % (knots + 1) != 0)
    return "expected a knot count whose pieces are whole stretches of " + refine_grid_key + " (" +
           std::to_string(refine_grid) + " is not a multiple of " + std::to_string(knots + 1) + "), found " + text;
  if (collision)
    return "expected 0 in a robot cell (a collision section or solid obstacles): the cell's continuous check certifies "
           "the cubic path only";
  return {};
}

std::string candidates_problem(long long candidates, const std::string& text) {
  return integer_range_problem(candidates, 1, kMaxCandidates, text);
}

std::string sparse_candidates_problem(int candidates, int points, MatrixMode matrix, const std::string& matrix_key) {
  if (resolve_matrix_mode(matrix, points) == MatrixMode::sparse && candidates >= points)
    return "expected fewer candidate successors than task points (" + std::to_string(points) + "), found " +
           std::to_string(candidates) + "; lower it or use " + matrix_key + ": dense";
  return {};
}

std::string matrix_mode_problem(const std::string& name) {
  for (MatrixMode m : {MatrixMode::dense, MatrixMode::sparse, MatrixMode::automatic})
    if (name == to_string(m)) return {};
  return "expected dense, sparse or auto, found '" + name + "'";
}

MatrixMode matrix_mode_from_string(const std::string& name) {
  for (MatrixMode m : {MatrixMode::dense, MatrixMode::sparse})
    if (name == to_string(m)) return m;
  return MatrixMode::automatic;
}

std::string plane_normal_problem(const Vec3& normal) {
  if (!(normal.norm() >= kMinPlaneNormalLength)) return "expected a nonzero normal, found a zero vector";
  return {};
}

Vec3 unit_plane_normal(const Vec3& normal) {
  return std::abs(normal.norm() - 1.0) <= kUnitLengthTolerance ? normal : normal.normalized();
}

std::string task_normal_problem(const Vec3& normal) {
  if (!(normal.cwiseAbs().maxCoeff() > 0)) return "expected a nonzero direction, found a zero vector";
  return {};
}

Vec3 unit_task_normal(const Vec3& normal) {
  if (std::abs(normal.norm() - 1.0) <= kUnitLengthTolerance) return normal;
  return (normal / normal.cwiseAbs().maxCoeff()).normalized();  // scaled first: no overflow for huge entries
}

std::string finite_problem(double value, const std::string& text) {
  if (!std::isfinite(value)) return "expected a finite number, found " + text;
  return {};
}

std::string positive_problem(double value, const std::string& text) {
  if (!(value > 0)) return "expected a number > 0, found " + text;
  return {};
}

std::string nonnegative_problem(double value, const std::string& text) {
  if (!(value >= 0)) return "expected a number >= 0, found " + text;
  return {};
}

std::string edge_length_problem(double value, const std::string& text) {
  if (!(value > 0)) return "expected an edge length > 0 m, found " + text;
  return {};
}

std::string stl_file_problem(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) return "STL file not found: " + path;
  return {};
}

std::string clearance_problem(double clearance, const std::string& text) {
  if (std::string p = nonnegative_problem(clearance, text); !p.empty()) return p;
  if (clearance > kMaxClearance)
    return "expected a clearance <= " + exact_text(kMaxClearance) + " m (a larger one is a unit mistake), found " + text;
  return {};
}

std::string detour_samples_problem(long long samples, const std::string& text) {
  return integer_range_problem(samples, 0, kMaxDetourSamples, text);
}

std::string allow_pair_problem(const std::string& first, const std::string& second,
                               const std::vector<std::pair<std::string, std::string>>& earlier) {
  if (first == second) return "expected two different links, found '" + first + "' twice";
  for (const auto& [x, y] : earlier)
    if ((x == first && y == second) || (x == second && y == first))
      return "the pair [" + first + ", " + second + "] is listed twice";
  return {};
}

std::string tool_radius_problem(double radius, const Vec3& tool_offset, const std::string& text) {
  if (std::string p = positive_problem(radius, text); !p.empty()) return p;
  if (tool_offset == Vec3::Zero())
    return "the tool's collision cylinder runs from the flange to the tool tip: give the tool a length_m or offset_m > 0";
  return {};
}

std::shared_ptr<const TriangleMesh> read_solid_mesh(const std::string& file, double scale, const std::string& where,
                                                    const std::string& key) {
  std::shared_ptr<const TriangleMesh> mesh = read_stl(file, scale);
  if (!mesh->closed)
    spdlog::warn("{}: {}: the mesh {} is open (not every edge is shared by exactly two triangles): distances to "
                 "its surface are checked, but an arm part wholly inside it would not be found",
                 where, key, file);
  return mesh;
}

std::string solid_name(const std::string& entry, const std::string& kind, const std::string& mesh_file) {
  return entry + " " + kind + (mesh_file.empty() ? std::string() : " " + std::filesystem::path(mesh_file).filename().string());
}

std::string ga_number_problem(double value, double min, bool min_inclusive, double max, const char* above_max,
                              const std::string& text) {
  if (min_inclusive ? !(value >= min) : !(value > min))
    return std::string("expected a number ") + (min_inclusive ? ">= " : "> ") + exact_text(min) + ", found " + text;
  if (!(value <= max))
    return "expected " + (above_max ? std::string(above_max) : "a number <= " + exact_text(max)) + ", found " + text;
  return {};
}

std::string transfer_number_problem(double value, double min, double max, const std::string& text) {
  if (!(value > min) || !(value <= max))
    return "expected a number > " + exact_text(min) + (std::isfinite(max) ? " and <= " + exact_text(max) : std::string()) +
           ", found " + text;
  return {};
}

std::string migrants_problem(const GaSettings& ga) {
  if (ga.migrants >= ga.population)
    return "expected migrants < population, found migrants " + std::to_string(ga.migrants) + " with population " +
           std::to_string(ga.population);
  return {};
}

namespace fs = std::filesystem;

namespace {

template <class>
inline constexpr bool kUnhandledKind = false;

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Knows the file being parsed, so every check can throw a complete InputError.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const YAML::Node& at, const std::string& what) const {
    std::string where = key;
    const YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
    if (mark.line >= 0) where += " (line " + std::to_string(mark.line + 1) + ")";
    throw InputError(file_, where, what);
  }

  // A value's problem (io/job_file.hpp, "One rule per value"), if any, reported at its key.
  void check(const std::string& problem, const std::string& key, const YAML::Node& at) const {
    if (!problem.empty()) fail(key, at, problem);
  }

  static std::string found(const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return "nothing";
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list of " + std::to_string(n.size()) + " items";
    return "a mapping";
  }

  // A mapping whose keys are all in `allowed`, each at most once.
  void check_map(const YAML::Node& n, const std::string& key, const std::vector<std::string>& allowed) const {
    if (!n.IsMap())
      fail(key, n, "expected a mapping with keys " + join_names(allowed) + ", found " + found(n));
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const std::string path = key.empty() ? k : key + "." + k;
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
        fail(path, kv.first, "unknown key '" + k + "' (expected one of: " + join_names(allowed) + ")");
      if (!seen.insert(k).second) fail(path, kv.first, "key '" + k + "' appears twice");
    }
  }

  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(key, n, "expected a string, found " + found(n));
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(key, n, "expected a number, found " + found(n));
    const std::string& s = n.Scalar();
    std::string lower = s;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (lower == ".nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == "nan" ||
        lower == "inf" || lower == "-inf" || lower == "infinity")
      fail(key, n, "expected a finite number, found '" + s + "'");
    const char* first = s.data() + (!s.empty() && s.front() == '+' ? 1 : 0);
    double v = 0;
    const auto [end, ec] = std::from_chars(first, s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      fail(key, n, "expected a number, found '" + s + "'");
    check(finite_problem(v, "'" + s + "'"), key, n);
    return v;
  }

  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    check(positive_problem(v, n.Scalar()), key, n);
    return v;
  }

  double nonnegative(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    check(nonnegative_problem(v, n.Scalar()), key, n);
    return v;
  }

  long long integer(const YAML::Node& n, const std::string& key, long long min) const {
    if (!n.IsScalar()) fail(key, n, "expected an integer, found " + found(n));
    const std::string& s = n.Scalar();
    const char* first = s.data() + (!s.empty() && s.front() == '+' ? 1 : 0);
    long long v = 0;
    const auto [end, ec] = std::from_chars(first, s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      fail(key, n, "expected an integer, found '" + s + "'");
    if (v < min) fail(key, n, "expected an integer >= " + std::to_string(min) + ", found " + s);
    return v;
  }

  // An integer of any size a long long holds: its range is the caller's rule.
  long long any_integer(const YAML::Node& n, const std::string& key) const {
    return integer(n, key, std::numeric_limits<long long>::min());
  }

  bool boolean(const YAML::Node& n, const std::string& key) const {
    if (n.IsScalar()) {
      const std::string& s = n.Scalar();
      if (s == "true" || s == "True" || s == "TRUE" || s == "yes" || s == "on") return true;
      if (s == "false" || s == "False" || s == "FALSE" || s == "no" || s == "off") return false;
    }
    fail(key, n, "expected true or false, found " + found(n));
  }

  Vec3 vec3(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 3) fail(key, n, "expected a list of 3 numbers, found " + found(n));
    Vec3 v;
    for (std::size_t k = 0; k < 3; ++k)
      v[static_cast<int>(k)] = number(n[k], key + "[" + std::to_string(k) + "]");
    return v;
  }

  // One number per joint: kMinDof..kMaxDof of them (the robot's count is checked against the
  // model once it is loaded, engine/pipeline/job_plan.cpp).
  JointVec joint_values(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() < static_cast<std::size_t>(kMinDof) || n.size() > static_cast<std::size_t>(kMaxDof))
      fail(key, n, "expected a list of one number per joint (" + std::to_string(kMinDof) + " to " +
                       std::to_string(kMaxDof) + "), found " + found(n));
    JointVec v(static_cast<int>(n.size()));
    for (std::size_t k = 0; k < n.size(); ++k)
      v[static_cast<int>(k)] = number(n[k], key + "[" + std::to_string(k) + "]");
    return v;
  }

  JointVec positive_joint_values(const YAML::Node& n, const std::string& key) const {
    const JointVec v = joint_values(n, key);
    for (std::size_t k = 0; k < n.size(); ++k)
      if (!(v[static_cast<int>(k)] > 0))
        fail(key + "[" + std::to_string(k) + "]", n[k], "expected a bound > 0, found " + n[k].Scalar());
    return v;
  }

  JointVec nonnegative_joint_values(const YAML::Node& n, const std::string& key) const {
    const JointVec v = joint_values(n, key);
    for (std::size_t k = 0; k < n.size(); ++k)
      check(nonnegative_problem(v[static_cast<int>(k)], n[k].Scalar()), key + "[" + std::to_string(k) + "]", n[k]);
    return v;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// Relative to the job file's directory; "~/" is the home directory.
fs::path resolve(const fs::path& job_dir, const std::string& p) {
  if (p == "~" || p.rfind("~/", 0) == 0) {
    const char* home = std::getenv("HOME");
    if (home && *home) return (fs::path(home) / p.substr(p.size() > 1 ? 2 : 1)).lexically_normal();
  }
  const fs::path path(p);
  return (path.is_absolute() ? path : job_dir / path).lexically_normal();
}

bool has_urdf_extension(const std::string& model) {
  std::string ext = fs::path(model).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".urdf";
}

// A tool longer than this is a unit mistake (millimetres written as metres), not a drill or a gun.
constexpr double kMaxToolLength = 5.0;  // m

// robot.tool: {length_m: L} along the flange z axis, or {offset_m: [x, y, z]} in the flange frame.
void parse_tool(const Reader& r, const YAML::Node& n, RobotConfig& robot) {
  r.check_map(n, "robot.tool", {"length_m", "offset_m", "radius_m"});
  if (n["length_m"].IsDefined() == n["offset_m"].IsDefined())
    r.fail("robot.tool", n, "expected exactly one of length_m (along the flange z axis) or offset_m ([x, y, z] in the "
                            "flange frame), found " + std::string(n["length_m"] ? "both" : "neither"));
  if (n["length_m"]) {
    robot.tool_offset = Vec3(0, 0, r.nonnegative(n["length_m"], "robot.tool.length_m"));
    robot.tool_as_length = true;
  } else {
    robot.tool_offset = r.vec3(n["offset_m"], "robot.tool.offset_m");
  }
  if (robot.tool_offset.norm() > kMaxToolLength)
    r.fail(n["length_m"] ? "robot.tool.length_m" : "robot.tool.offset_m", n["length_m"] ? n["length_m"] : n["offset_m"],
           "expected a tool of at most " + exact_text(kMaxToolLength) + " m, found " + exact_text(robot.tool_offset.norm()) +
               " m");
  if (n["radius_m"]) {
    robot.tool_radius_m = r.number(n["radius_m"], "robot.tool.radius_m");
    r.check(tool_radius_problem(robot.tool_radius_m, robot.tool_offset, n["radius_m"].Scalar()), "robot.tool.radius_m",
            n["radius_m"]);
  }
}

void parse_robot(const Reader& r, const YAML::Node& n, const fs::path& job_dir, RobotConfig& robot) {
  r.check_map(n, "robot",
              {"model", "base_link", "tip_link", "joints", "locked", "torque_limits", "velocity_limits",
               "position_limits", "friction", "payload", "tool"});
  if (!n["model"])
    r.fail(
        "robot.model", n,
        "missing required key: a preset name (" + join_names(preset_names()) + ") or a path to a .urdf file");
  const std::string model = r.text(n["model"], "robot.model");
  if (has_urdf_extension(model)) {
    const fs::path urdf = resolve(job_dir, model);
    if (!fs::is_regular_file(urdf))
      r.fail("robot.model", n["model"], "URDF file not found: " + urdf.string());
    robot.model = urdf.string();
  } else {
    const std::vector<std::string> presets = preset_names();
    if (std::find(presets.begin(), presets.end(), model) == presets.end())
      r.fail(
          "robot.model", n["model"],
          "expected a preset (" + join_names(presets) + ") or a path ending in .urdf, found '" + model + "'");
    robot.model = model;
  }
  for (const char* urdf_key : {"base_link", "tip_link", "joints", "locked"})
    if (n[urdf_key] && !robot.is_urdf())
      r.fail(std::string("robot.") + urdf_key, n[urdf_key],
             std::string(urdf_key) + " applies to URDF models only; the preset '" + model +
                 "' defines its own chain (any wrist joints are fixed at 0)");
  if (n["base_link"]) robot.base_link = r.text(n["base_link"], "robot.base_link");
  if (n["tip_link"]) robot.tip_link = r.text(n["tip_link"], "robot.tip_link");
  if (n["joints"]) {
    const YAML::Node j = n["joints"];
    if (!j.IsSequence() || j.size() < static_cast<std::size_t>(kMinDof) || j.size() > static_cast<std::size_t>(kMaxDof))
      r.fail("robot.joints", j,
             "expected a list of the " + std::to_string(kMinDof) + " to " + std::to_string(kMaxDof) +
                 " moving joint names, found " + Reader::found(j));
    for (std::size_t k = 0; k < j.size(); ++k) {
      const std::string name = r.text(j[k], "robot.joints[" + std::to_string(k) + "]");
      if (std::find(robot.joints.begin(), robot.joints.end(), name) != robot.joints.end())
        r.fail("robot.joints[" + std::to_string(k) + "]", j[k], "joint '" + name + "' is listed twice");
      robot.joints.push_back(name);
    }
  }
  if (n["locked"]) {
    const YAML::Node l = n["locked"];
    if (!l.IsMap())
      r.fail("robot.locked", l, "expected a mapping joint name → position, found " + Reader::found(l));
    for (const auto& kv : l) {
      const std::string name = r.text(kv.first, "robot.locked");
      const std::string key = "robot.locked." + name;
      if (std::find(robot.joints.begin(), robot.joints.end(), name) != robot.joints.end())
        r.fail(key, kv.first,
               "joint '" + name + "' is a positioning joint (robot.joints) and cannot be locked");
      if (!robot.locked.emplace(name, r.number(kv.second, key)).second)
        r.fail(key, kv.first, "joint '" + name + "' appears twice");
    }
  }
  if (n["torque_limits"]) robot.torque_limits = r.positive_joint_values(n["torque_limits"], "robot.torque_limits");
  if (n["velocity_limits"])
    robot.velocity_limits = r.positive_joint_values(n["velocity_limits"], "robot.velocity_limits");
  if (n["position_limits"]) {
    const YAML::Node p = n["position_limits"];
    if (!p.IsSequence() || p.size() < static_cast<std::size_t>(kMinDof) || p.size() > static_cast<std::size_t>(kMaxDof))
      r.fail("robot.position_limits", p,
             "expected a list of one [lower, upper] pair (rad) per joint (" + std::to_string(kMinDof) + " to " +
                 std::to_string(kMaxDof) + "), found " + Reader::found(p));
    std::vector<std::array<double, 2>> limits(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
      const std::string key = "robot.position_limits[" + std::to_string(k) + "]";
      if (!p[k].IsSequence() || p[k].size() != 2)
        r.fail(key, p[k], "expected [lower, upper] in rad, found " + Reader::found(p[k]));
      limits[k] = {r.number(p[k][0], key + "[0]"), r.number(p[k][1], key + "[1]")};
      if (!(limits[k][0] < limits[k][1]))
        r.fail(key, p[k],
               "expected lower < upper, found [" + p[k][0].Scalar() + ", " + p[k][1].Scalar() + "]");
    }
    robot.position_limits = limits;
  }
  if (n["friction"]) {
    const YAML::Node f = n["friction"];
    r.check_map(f, "robot.friction", {"viscous", "coulomb"});
    if (f["viscous"]) robot.viscous = r.nonnegative_joint_values(f["viscous"], "robot.friction.viscous");
    if (f["coulomb"]) robot.coulomb = r.nonnegative_joint_values(f["coulomb"], "robot.friction.coulomb");
  }
  if (n["payload"]) robot.payload = r.nonnegative(n["payload"], "robot.payload");
  if (n["tool"]) parse_tool(r, n["tool"], robot);
}

IkSelection parse_ik(const Reader& r, const YAML::Node& n) {
  if (n.IsScalar() && n.Scalar() == "all") return IkSelection::every();
  IkSelection ik;
  ik.branches.clear();
  auto add = [&](const YAML::Node& b, const std::string& key) {
    const std::string name = r.text(b, key);
    r.check(ik_branch_problem(name, ik.branches), key, b);
    ik.branches.push_back(name);
  };
  if (n.IsScalar()) {
    add(n, "task.ik");
    return ik;
  }
  if (!n.IsSequence() || n.size() == 0)
    r.fail("task.ik", n, "expected all, a branch name or a list of branch names, found " + Reader::found(n));
  for (std::size_t k = 0; k < n.size(); ++k) add(n[k], "task.ik[" + std::to_string(k) + "]");
  return ik;
}

// task.normal made unit; zero is an error naming the key.
Vec3 task_normal(const Reader& r, const YAML::Node& n, const std::string& key) {
  const Vec3 v = r.vec3(n, key);
  r.check(task_normal_problem(v), key, n);
  return unit_task_normal(v);
}

ToolRotation parse_tool_rotation(const Reader& r, const YAML::Node& n) {
  const std::string key = "task.tool_rotation";
  r.check_map(n, key, {"step_deg", "angles_deg", "min_deg", "max_deg"});
  ToolRotation t;
  if (n["angles_deg"]) {
    for (const char* k : {"step_deg", "min_deg", "max_deg"})
      if (n[k])
        r.fail(key + "." + k, n[k], "angles_deg lists the rotations itself; remove " + std::string(k) +
                                        " (or use step_deg with min_deg/max_deg)");
    const YAML::Node a = n["angles_deg"];
    r.check(tool_angle_count_problem(a.IsSequence() ? a.size() : 0, Reader::found(a)), key + ".angles_deg", a);
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::string akey = key + ".angles_deg[" + std::to_string(k) + "]";
      const double v = r.number(a[k], akey);
      r.check(tool_angle_problem(v, a[k].Scalar(), t.angles_deg), akey, a[k]);
      t.angles_deg.push_back(v);
    }
    return t;
  }
  if (const YAML::Node v = n["step_deg"]) {
    t.step_deg = r.number(v, key + ".step_deg");
    r.check(tool_step_problem(t.step_deg, v.Scalar()), key + ".step_deg", v);
  }
  if (n["min_deg"]) t.min_deg = r.number(n["min_deg"], key + ".min_deg");
  if (n["max_deg"]) t.max_deg = r.number(n["max_deg"], key + ".max_deg");
  for (const char* k : {"min_deg", "max_deg"})
    if (n[k]) r.check(tool_angle_problem(std::string(k) == "min_deg" ? t.min_deg : t.max_deg, n[k].Scalar(), {}), key + "." + k, n[k]);
  r.check(tool_range_problem(t.min_deg, t.max_deg), n["max_deg"] ? key + ".max_deg" : key + ".min_deg",
          n["max_deg"] ? n["max_deg"] : n["min_deg"]);
  r.check(tool_step_count_problem(t), key + ".step_deg", n["step_deg"] ? n["step_deg"] : n);
  return t;
}

void parse_task(const Reader& r, const YAML::Node& n, const fs::path& job_dir, TaskConfig& task) {
  r.check_map(n, "task", {"points", "tour", "start", "ik", "plane_tolerance", "normal", "tool_rotation", "standoff_m"});
  const YAML::Node pts = n["points"];
  if (!pts)
    r.fail("task.points", n, "missing required key: a CSV file (header x,y,z) or a list of [x, y, z]");
  if (pts.IsScalar()) {
    const fs::path csv = resolve(job_dir, pts.Scalar());
    if (!fs::is_regular_file(csv)) r.fail("task.points", pts, "point file not found: " + csv.string());
    task.points_file = csv.string();
    TaskPointsCsv csv_points = read_task_points_csv(task.points_file);
    task.points = std::move(csv_points.points);
    task.normals = std::move(csv_points.normals);
  } else if (pts.IsSequence()) {
    for (std::size_t k = 0; k < pts.size(); ++k)
      task.points.push_back(r.vec3(pts[k], "task.points[" + std::to_string(k) + "]"));
  } else {
    r.fail("task.points", pts,
           "expected a CSV file name or a list of [x, y, z], found " + Reader::found(pts));
  }
  r.check(point_count_problem(task.points.size()), "task.points", pts);
  r.check(distinct_points_problem(task.points), "task.points", pts);
  if (n["tour"]) {
    const std::string tour = r.text(n["tour"], "task.tour");
    if (tour == "closed")
      task.tour = TourKind::closed;
    else if (tour == "open")
      task.tour = TourKind::open;
    else
      r.fail("task.tour", n["tour"], "expected closed or open, found '" + tour + "'");
  }
  if (n["start"]) {
    const YAML::Node s = n["start"];
    if (s.IsScalar() && s.Scalar() == "home") {
      task.start.kind = TourStart::Kind::home;
    } else {
      if (!s.IsScalar())
        r.fail("task.start", s, "expected home or a 0-based point index, found " + Reader::found(s));
      const std::string& v = s.Scalar();
      long long index = -1;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), index);
      if (v.empty() || ec != std::errc() || end != v.data() + v.size())
        r.fail("task.start", s, "expected home or a 0-based point index, found '" + v + "'");
      r.check(start_point_problem(index, task.points.size(), v), "task.start", s);
      task.start.kind = TourStart::Kind::point;
      task.start.point = static_cast<int>(index);
    }
  }
  if (n["ik"]) task.ik = parse_ik(r, n["ik"]);
  if (n["normal"]) task.normal = task_normal(r, n["normal"], "task.normal");
  if (n["tool_rotation"]) task.tool_rotation = parse_tool_rotation(r, n["tool_rotation"]);
  if (const YAML::Node v = n["standoff_m"]) {
    task.standoff_m = r.number(v, "task.standoff_m");
    r.check(standoff_problem(task.standoff_m, v.Scalar()), "task.standoff_m", v);
  }
  if (const YAML::Node v = n["plane_tolerance"]) {
    task.plane_tolerance = r.number(v, "task.plane_tolerance");
    r.check(plane_tolerance_problem(task.plane_tolerance, v.Scalar()), "task.plane_tolerance", v);
  }
}

PlaneObstacle parse_plane(const Reader& r, const YAML::Node& p, const std::string& pkey) {
  r.check_map(p, pkey, {"point", "normal", "clearance"});
  if (!p["point"]) r.fail(pkey + ".point", p, "missing required key: a point [x, y, z] on the plane (m)");
  if (!p["normal"])
    r.fail(pkey + ".normal", p,
           "missing required key: the normal [nx, ny, nz] (the side the tool must not enter)");
  PlaneObstacle o;
  o.point = r.vec3(p["point"], pkey + ".point");
  const Vec3 normal = r.vec3(p["normal"], pkey + ".normal");
  r.check(plane_normal_problem(normal), pkey + ".normal", p["normal"]);
  o.normal = unit_plane_normal(normal);
  if (p["clearance"]) o.clearance = r.nonnegative(p["clearance"], pkey + ".clearance");
  return o;
}

// pose: {xyz: [x, y, z], rpy: [roll, pitch, yaw]}, both optional (zero): local → world.
void parse_pose(const Reader& r, const YAML::Node& n, const std::string& key, JobSolid& solid) {
  if (!n) return;
  r.check_map(n, key, {"xyz", "rpy"});
  if (n["xyz"]) solid.xyz = r.vec3(n["xyz"], key + ".xyz");
  if (n["rpy"]) solid.rpy = r.vec3(n["rpy"], key + ".rpy");
  solid.obstacle.pose = Pose{rotation_from_rpy(solid.rpy), solid.xyz};
}

double required_positive(const Reader& r, const YAML::Node& n, const std::string& key, const char* field,
                         const std::string& what) {
  if (!n[field]) r.fail(key + "." + field, n, "missing required key: " + what);
  return r.positive(n[field], key + "." + field);
}

// box, cylinder, sphere or mesh: the solid's shape and pose (a mesh file is read here, so that
// every problem with it is found before any work starts).
JobSolid parse_solid(const Reader& r, const YAML::Node& n, const std::string& kind, const std::string& key,
                     const fs::path& job_dir) {
  JobSolid solid;
  if (kind == "box") {
    r.check_map(n, key, {"size", "pose"});
    if (!n["size"]) r.fail(key + ".size", n, "missing required key: the edge lengths [sx, sy, sz] (m)");
    const Vec3 size = r.vec3(n["size"], key + ".size");
    for (int a = 0; a < 3; ++a)
      r.check(edge_length_problem(size[a], n["size"][a].Scalar()), key + ".size[" + std::to_string(a) + "]", n["size"][a]);
    solid.obstacle.shape = Box{size};
  } else if (kind == "cylinder") {
    r.check_map(n, key, {"radius", "length", "pose"});
    const double radius = required_positive(r, n, key, "radius", "the radius (m)");
    solid.obstacle.shape = Cylinder{radius, required_positive(r, n, key, "length", "the length along the local z axis (m)")};
  } else if (kind == "sphere") {
    r.check_map(n, key, {"radius", "pose"});
    solid.obstacle.shape = Sphere{required_positive(r, n, key, "radius", "the radius (m)")};
  } else {
    r.check_map(n, key, {"file", "pose", "scale"});
    if (!n["file"]) r.fail(key + ".file", n, "missing required key: the STL file (relative to the job file)");
    const fs::path file = resolve(job_dir, r.text(n["file"], key + ".file"));
    r.check(stl_file_problem(file.string()), key + ".file", n["file"]);
    if (n["scale"]) solid.mesh_scale = r.positive(n["scale"], key + ".scale");
    solid.mesh_file = file.string();
    solid.obstacle.shape = read_solid_mesh(solid.mesh_file, solid.mesh_scale, r.file(), key);
  }
  parse_pose(r, n["pose"], key + ".pose", solid);
  solid.obstacle.name = solid_name(key.substr(0, key.rfind('.')), kind, solid.mesh_file);
  return solid;
}

void parse_obstacles(const Reader& r, const YAML::Node& n, const fs::path& job_dir, JobConfig& job) {
  if (!n.IsSequence())
    r.fail("obstacles", n,
           "expected a list of {plane: ...}, {box: ...}, {cylinder: ...}, {sphere: ...} or {mesh: ...}, found " +
               Reader::found(n));
  const std::vector<std::string> kinds = {"plane", "box", "cylinder", "sphere", "mesh"};
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string key = "obstacles[" + std::to_string(k) + "]";
    r.check_map(n[k], key, kinds);
    if (n[k].size() != 1)
      r.fail(key, n[k], "expected exactly one of " + join_names(kinds) + ", found " + std::to_string(n[k].size()) + " keys");
    const std::string kind = n[k].begin()->first.Scalar();
    if (kind == "plane")
      job.obstacles.push_back(parse_plane(r, n[k]["plane"], key + ".plane"));
    else
      job.solids.push_back(parse_solid(r, n[k][kind], kind, key + "." + kind, job_dir));
  }
}

// collision: {self, clearance_m, allow: [[link_a, link_b], ...], detour_samples}.
void parse_collision(const Reader& r, const YAML::Node& n, CollisionSettings& c) {
  r.check_map(n, "collision", {"self", "clearance_m", "allow", "detour_samples"});
  if (n["self"]) c.self = r.boolean(n["self"], "collision.self");
  if (const YAML::Node v = n["detour_samples"]) {
    const long long samples = r.any_integer(v, "collision.detour_samples");
    r.check(detour_samples_problem(samples, v.Scalar()), "collision.detour_samples", v);
    c.detour_samples = static_cast<int>(samples);
  }
  if (const YAML::Node v = n["clearance_m"]) {
    c.clearance = r.number(v, "collision.clearance_m");
    r.check(clearance_problem(c.clearance, v.Scalar()), "collision.clearance_m", v);
  }
  if (n["allow"]) {
    const YAML::Node a = n["allow"];
    if (!a.IsSequence()) r.fail("collision.allow", a, "expected a list of [link_a, link_b] pairs, found " + Reader::found(a));
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::string key = "collision.allow[" + std::to_string(k) + "]";
      if (!a[k].IsSequence() || a[k].size() != 2)
        r.fail(key, a[k], "expected a pair [link_a, link_b] of link names, found " + Reader::found(a[k]));
      const std::string first = r.text(a[k][0], key + "[0]"), second = r.text(a[k][1], key + "[1]");
      r.check(allow_pair_problem(first, second, c.allow), key, a[k]);
      c.allow.emplace_back(first, second);
    }
  }
}

// Every key and bound comes from the TransferSettings field table, so a new setting is a job key.
// Besides the table's keys: refine_grid (JobConfig::refine_grid), 0 or above the grid, and
// refine_knots (JobConfig::refine_knots) by refine_knots_problem.
void parse_transfer(const Reader& r, const YAML::Node& n, TransferSettings& t, int& refine_grid, int& refine_knots,
                    bool collision) {
  std::vector<std::string> keys;
  for_each_setting_field([&](const auto& field) { keys.emplace_back(field.name); });
  keys.emplace_back("refine_grid");
  keys.emplace_back("refine_knots");
  r.check_map(n, "transfer", keys);
  for_each_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    const YAML::Node v = n[field.name];
    if (!v) return;
    const std::string key = std::string("transfer.") + field.name;
    T& out = t.*field.member;
    if constexpr (std::is_same_v<T, bool>) {
      out = r.boolean(v, key);
    } else if constexpr (std::is_same_v<T, int>) {
      const long long value = r.any_integer(v, key);
      r.check(transfer_setting_problem(field, value, v.Scalar()), key, v);
      out = static_cast<int>(value);
    } else if constexpr (std::is_same_v<T, double>) {
      out = r.number(v, key);
      r.check(transfer_setting_problem(field, out, v.Scalar()), key, v);
    } else if constexpr (std::is_same_v<T, PathOptimizer>) {
      const std::string name = r.text(v, key);
      try {
        out = path_optimizer_from_string(name);
      } catch (const std::invalid_argument& e) {
        r.fail(key, v, e.what());
      }
    } else {
      static_assert(kUnhandledKind<T>, "parse_transfer: a TransferSettings field of a new kind");
    }
  });
  if (const YAML::Node v = n["refine_grid"]) {
    const long long value = r.any_integer(v, "transfer.refine_grid");
    r.check(refine_grid_problem(value, t.grid, "transfer.grid", v.Scalar()), "transfer.refine_grid", v);
    refine_grid = static_cast<int>(value);
  }
  if (const YAML::Node v = n["refine_knots"]) {
    const long long value = r.any_integer(v, "transfer.refine_knots");
    r.check(refine_knots_problem(value, refine_grid, collision, "transfer.refine_grid", v.Scalar()),
            "transfer.refine_knots", v);
    refine_knots = static_cast<int>(value);
  }
}

// Besides matrix and candidates, every key and bound comes from the GaSettings field table (its
// entries of scope job), so a new GA setting of the table is a job key.
void parse_sequence(const Reader& r, const YAML::Node& n, SequenceConfig& s) {
  std::vector<std::string> keys{"matrix", "candidates"};
  for_each_ga_setting_field([&](const auto& field) {
    if (field.scope == GaSettingScope::job) keys.emplace_back(field.name);
  });
  r.check_map(n, "sequence", keys);
  if (n["matrix"]) {
    const std::string m = r.text(n["matrix"], "sequence.matrix");
    r.check(matrix_mode_problem(m), "sequence.matrix", n["matrix"]);
    s.matrix = matrix_mode_from_string(m);
  }
  if (const YAML::Node v = n["candidates"]) {
    const long long value = r.any_integer(v, "sequence.candidates");
    r.check(candidates_problem(value, v.Scalar()), "sequence.candidates", v);
    s.candidates = static_cast<int>(value);
  }
  for_each_ga_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    if (field.scope != GaSettingScope::job) return;
    const YAML::Node v = n[field.name];
    if (!v) return;
    const std::string key = std::string("sequence.") + field.name;
    T& out = s.ga.*field.member;
    if constexpr (std::is_same_v<T, int>) {
      const long long value = r.any_integer(v, key);
      r.check(ga_setting_problem(field, value, v.Scalar()), key, v);
      out = static_cast<int>(value);
    } else if constexpr (std::is_same_v<T, double>) {
      out = r.number(v, key);
      r.check(ga_setting_problem(field, out, v.Scalar()), key, v);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      const std::string text = v.IsScalar() ? v.Scalar() : "";
      std::uint64_t value = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (text.empty() || ec != std::errc() || end != text.data() + text.size())
        r.fail(key, v, "expected an integer in [0, 2^64), found " + Reader::found(v));
      out = value;
    } else {
      static_assert(kUnhandledKind<T>, "parse_sequence: a GaSettings field of a new kind");
    }
  });
  r.check(migrants_problem(s.ga), n["migrants"] ? "sequence.migrants" : "sequence.population",
          n["migrants"] ? n["migrants"] : n["population"]);
}

void parse_output(const Reader& r, const YAML::Node& n, const fs::path& job_dir, OutputConfig& o) {
  r.check_map(n, "output", {"dir", "cache", "trajectory_rate", "export", "export_rate"});
  if (n["dir"]) o.dir = resolve(job_dir, r.text(n["dir"], "output.dir")).string();
  if (n["cache"]) {
    const std::string cache = r.text(n["cache"], "output.cache");
    o.cache = cache == "none" ? std::string() : resolve(job_dir, cache).string();
  }
  if (n["trajectory_rate"]) {
    o.trajectory_rate = r.positive(n["trajectory_rate"], "output.trajectory_rate");
    if (o.trajectory_rate > 100000)
      r.fail("output.trajectory_rate", n["trajectory_rate"], "expected a rate <= 100000 Hz, found " + n["trajectory_rate"].Scalar());
  }
  if (const YAML::Node ex = n["export"]) {
    if (!ex.IsSequence()) r.fail("output.export", ex, "expected a list of ros2, urscript, csv, found " + Reader::found(ex));
    for (const YAML::Node& f : ex) {
      const std::string format = r.text(f, "output.export");
      if (format != "ros2" && format != "urscript" && format != "csv")
        r.fail("output.export", f, "expected ros2, urscript or csv, found '" + format + "'");
      if (std::find(o.exports.begin(), o.exports.end(), format) != o.exports.end())
        r.fail("output.export", f, "lists " + format + " twice");
      o.exports.push_back(format);
    }
  }
  if (n["export_rate"]) {
    o.export_rate = r.positive(n["export_rate"], "output.export_rate");
    if (*o.export_rate > 100000)
      r.fail("output.export_rate", n["export_rate"], "expected a rate <= 100000 Hz, found " + n["export_rate"].Scalar());
  }
}

std::string check_name(const Reader& r, const YAML::Node& n) {
  if (!n) r.fail("name", n, "missing required key: the job name (used for the output directory out/<name>)");
  const std::string name = r.text(n, "name");
  if (name == "." || name == ".." || name.find_first_of("/\\") != std::string::npos ||
      name.find_first_of("\n\r\t") != std::string::npos)
    r.fail("name", n,
           "expected a name usable as a directory name (no '/', '\\', or control characters), found '" +
               name + "'");
  return name;
}

}  // namespace

bool RobotConfig::is_urdf() const { return has_urdf_extension(model); }

const char* to_string(MatrixMode m) {
  return m == MatrixMode::dense ? "dense" : m == MatrixMode::sparse ? "sparse" : "auto";
}

MatrixMode resolve_matrix_mode(MatrixMode m, int points) {
  if (m != MatrixMode::automatic) return m;
  return points > kSparseAutoPoints ? MatrixMode::sparse : MatrixMode::dense;
}

const char* to_string(TourKind k) { return k == TourKind::open ? "open" : "closed"; }

IkSelection IkSelection::every() {
  IkSelection ik;
  ik.all = true;
  ik.branches.assign(kIkBranchNames.begin(), kIkBranchNames.end());
  return ik;
}

bool IkSelection::allows(const std::string& branch) const {
  if (all) return true;
  // An arm branch allows the wrist branches of it: front_up allows front_up_flip.
  return std::any_of(branches.begin(), branches.end(), [&](const std::string& b) {
    return branch == b || (branch.size() > b.size() && branch.compare(0, b.size(), b) == 0 && branch[b.size()] == '_');
  });
}

std::vector<double> ToolRotation::angles() const {
  if (!angles_deg.empty()) return angles_deg;
  // The rounding allowance keeps max_deg itself when the range is a multiple of the step (0..90 by
  // 30 gives 90 too); over a whole turn max_deg is min_deg again and is left out.
  constexpr double kAngleRounding = 1e-9;  // degrees
  const bool whole_turn = max_deg - min_deg >= 360.0 - kAngleRounding;
  std::vector<double> out;
  for (int k = 0; out.size() <= static_cast<std::size_t>(kMaxToolRotations); ++k) {  // past the cap: the caller reports it
    const double offset = k * step_deg;
    if (whole_turn ? offset >= 360.0 - kAngleRounding : offset > max_deg - min_deg + kAngleRounding) break;
    out.push_back(min_deg + offset);
  }
  return out;
}

std::string default_cache_path() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  fs::path base;
  if (xdg && *xdg && fs::path(xdg).is_absolute()) {
    base = xdg;
  } else {
    const char* home = std::getenv("HOME");
    base = fs::path(home && *home ? home : ".") / ".cache";
  }
  return fs::absolute(base / "robotour" / "transfers.h5").lexically_normal().string();
}

JobConfig default_job() {
  JobConfig job;
  job.output.cache = default_cache_path();
  return job;
}

JobConfig parse_job_file(const std::string& path) {
  const Reader r(path);
  if (!fs::is_regular_file(path)) throw InputError(path, "", "job file not found");
  YAML::Node loaded;
  try {
    loaded = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line >= 0 ? "line " + std::to_string(e.mark.line + 1) : "",
                     "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("cannot read the job file: ") + e.what());
  }
  const YAML::Node root = loaded;  // const: lookups of absent keys must never insert them
  if (!root.IsMap())
    r.fail("(top level)", root,
           "expected a mapping with name, robot, task, ..., found " + Reader::found(root));
  r.check_map(root, "", {"name", "robot", "task", "obstacles", "collision", "transfer", "sequence", "output"});

  JobConfig job = default_job();
  job.job_file = fs::absolute(path).lexically_normal().string();
  const fs::path job_dir = fs::path(job.job_file).parent_path();
  job.name = check_name(r, root["name"]);
  if (!root["robot"]) r.fail("robot", root, "missing required key robot (with at least robot.model)");
  parse_robot(r, root["robot"], job_dir, job.robot);
  if (!root["task"]) r.fail("task", root, "missing required key task (with at least task.points)");
  parse_task(r, root["task"], job_dir, job.task);
  if (root["obstacles"]) parse_obstacles(r, root["obstacles"], job_dir, job);
  if (root["collision"]) parse_collision(r, root["collision"], job.collision);
  // Solid obstacles keep the whole arm out: they turn collision checking on, with the defaults.
  job.collision.enabled = root["collision"] || !job.solids.empty();
  if (root["transfer"])
    parse_transfer(r, root["transfer"], job.transfer, job.refine_grid, job.refine_knots, job.collision.enabled);
  if (root["sequence"]) parse_sequence(r, root["sequence"], job.sequence);
  if (root["output"]) parse_output(r, root["output"], job_dir, job.output);
  const YAML::Node seq = root["sequence"];
  r.check(sparse_candidates_problem(job.sequence.candidates, static_cast<int>(job.task.points.size()), job.sequence.matrix,
                                    "sequence.matrix"),
          "sequence.candidates", seq && seq["candidates"] ? seq["candidates"] : seq);
  if (job.output.dir.empty())
    job.output.dir = fs::absolute(fs::path("out") / job.name).lexically_normal().string();
  return job;
}

// ---- rendering -------------------------------------------------------------------------------

namespace {


void emit_vec3(YAML::Emitter& e, const Vec3& v) {
  e << YAML::Flow << YAML::BeginSeq << exact_text(v.x()) << exact_text(v.y()) << exact_text(v.z()) << YAML::EndSeq;
}

void emit_solid(YAML::Emitter& e, const JobSolid& solid) {
  e << YAML::BeginMap;
  std::visit(
      [&](const auto& shape) {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, Box>) {
          e << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "size" << YAML::Value;
          emit_vec3(e, shape.size);
        } else if constexpr (std::is_same_v<T, Cylinder>) {
          e << YAML::Key << "cylinder" << YAML::Value << YAML::Flow << YAML::BeginMap;
          e << YAML::Key << "radius" << YAML::Value << exact_text(shape.radius);
          e << YAML::Key << "length" << YAML::Value << exact_text(shape.length);
        } else if constexpr (std::is_same_v<T, Sphere>) {
          e << YAML::Key << "sphere" << YAML::Value << YAML::Flow << YAML::BeginMap;
          e << YAML::Key << "radius" << YAML::Value << exact_text(shape.radius);
        } else {
          e << YAML::Key << "mesh" << YAML::Value << YAML::Flow << YAML::BeginMap;
          e << YAML::Key << "file" << YAML::Value << solid.mesh_file;
          e << YAML::Key << "scale" << YAML::Value << exact_text(solid.mesh_scale);
        }
      },
      solid.obstacle.shape);
  e << YAML::Key << "pose" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "xyz" << YAML::Value;
  emit_vec3(e, solid.xyz);
  e << YAML::Key << "rpy" << YAML::Value;
  emit_vec3(e, solid.rpy);
  e << YAML::EndMap << YAML::EndMap;
  if (const auto* mesh = std::get_if<std::shared_ptr<const TriangleMesh>>(&solid.obstacle.shape))
    e << YAML::Comment(std::to_string((*mesh)->triangles.size()) + " triangles, " + ((*mesh)->closed ? "closed" : "open"));
  e << YAML::EndMap;
}

void emit_joint_values(YAML::Emitter& e, const JointVec& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (int j = 0; j < v.size(); ++j) e << exact_text(v[j]);
  e << YAML::EndSeq;
}

}  // namespace

std::string describe_job(const JobConfig& job) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << job.name;

  const RobotConfig& r = job.robot;
  e << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "model" << YAML::Value << r.model;
  if (!r.torque_limits || !r.velocity_limits || !r.position_limits)
    e << YAML::Comment("bounds not set below are the model's own");
  if (!r.base_link.empty()) e << YAML::Key << "base_link" << YAML::Value << r.base_link;
  if (!r.tip_link.empty()) e << YAML::Key << "tip_link" << YAML::Value << r.tip_link;
  if (!r.joints.empty()) e << YAML::Key << "joints" << YAML::Value << YAML::Flow << r.joints;
  if (!r.locked.empty()) {
    e << YAML::Key << "locked" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [joint, value] : r.locked) e << YAML::Key << joint << YAML::Value << exact_text(value);
    e << YAML::EndMap;
  }
  if (r.torque_limits) {
    e << YAML::Key << "torque_limits" << YAML::Value;
    emit_joint_values(e, *r.torque_limits);
  }
  if (r.velocity_limits) {
    e << YAML::Key << "velocity_limits" << YAML::Value;
    emit_joint_values(e, *r.velocity_limits);
  }
  if (r.position_limits) {
    e << YAML::Key << "position_limits" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& lh : *r.position_limits)
      e << YAML::Flow << YAML::BeginSeq << exact_text(lh[0]) << exact_text(lh[1]) << YAML::EndSeq;
    e << YAML::EndSeq;
  }
  if (r.viscous || r.coulomb) {
    e << YAML::Key << "friction" << YAML::Value << YAML::BeginMap;
    if (r.viscous) {
      e << YAML::Key << "viscous" << YAML::Value;
      emit_joint_values(e, *r.viscous);
    }
    if (r.coulomb) {
      e << YAML::Key << "coulomb" << YAML::Value;
      emit_joint_values(e, *r.coulomb);
    }
    e << YAML::EndMap;
  }
  e << YAML::Key << "payload" << YAML::Value << exact_text(r.payload);
  if (r.tool_offset != Vec3::Zero()) {
    e << YAML::Key << "tool" << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (r.tool_as_length) {
      e << YAML::Key << "length_m" << YAML::Value << exact_text(r.tool_offset.z());
    } else {
      e << YAML::Key << "offset_m" << YAML::Value;
      emit_vec3(e, r.tool_offset);
    }
    if (r.tool_radius_m > 0) e << YAML::Key << "radius_m" << YAML::Value << exact_text(r.tool_radius_m);
    e << YAML::EndMap;
  }
  e << YAML::EndMap;

  const TaskConfig& t = job.task;
  e << YAML::Key << "task" << YAML::Value << YAML::BeginMap;
  if (!t.points_file.empty()) {
    e << YAML::Key << "points" << YAML::Value << t.points_file
      << YAML::Comment(std::to_string(t.points.size()) + " points" + (t.normals.empty() ? "" : ", with normals"));
  } else {
    e << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
    for (const Vec3& p : t.points) emit_vec3(e, p);
    e << YAML::EndSeq;
  }
  e << YAML::Key << "tour" << YAML::Value << to_string(t.tour);
  if (t.start.kind == TourStart::Kind::home) e << YAML::Key << "start" << YAML::Value << "home";
  if (t.start.kind == TourStart::Kind::point) e << YAML::Key << "start" << YAML::Value << t.start.point;
  e << YAML::Key << "ik" << YAML::Value;
  if (t.ik.all)
    e << "all";
  else if (t.ik.branches.size() == 1)
    e << t.ik.branches.front();
  else
    e << YAML::Flow << t.ik.branches;
  e << YAML::Key << "plane_tolerance" << YAML::Value << exact_text(t.plane_tolerance);
  if (t.normal) {
    e << YAML::Key << "normal" << YAML::Value;
    emit_vec3(e, *t.normal);
  }
  e << YAML::Key << "tool_rotation" << YAML::Value << YAML::Flow << YAML::BeginMap;
  if (!t.tool_rotation.angles_deg.empty()) {
    e << YAML::Key << "angles_deg" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double a : t.tool_rotation.angles_deg) e << exact_text(a);
    e << YAML::EndSeq;
  } else {
    e << YAML::Key << "step_deg" << YAML::Value << exact_text(t.tool_rotation.step_deg);
    e << YAML::Key << "min_deg" << YAML::Value << exact_text(t.tool_rotation.min_deg);
    e << YAML::Key << "max_deg" << YAML::Value << exact_text(t.tool_rotation.max_deg);
  }
  e << YAML::EndMap << YAML::Comment("six-axis arms only");
  e << YAML::Key << "standoff_m" << YAML::Value << exact_text(t.standoff_m);
  e << YAML::EndMap;

  e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const PlaneObstacle& o : job.obstacles) {
    e << YAML::BeginMap << YAML::Key << "plane" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "point" << YAML::Value;
    emit_vec3(e, o.point);
    e << YAML::Key << "normal" << YAML::Value;
    emit_vec3(e, o.normal);
    e << YAML::Key << "clearance" << YAML::Value << exact_text(o.clearance);
    e << YAML::EndMap << YAML::EndMap;
  }
  for (const JobSolid& solid : job.solids) emit_solid(e, solid);
  e << YAML::EndSeq;

  const CollisionSettings& c = job.collision;
  if (c.enabled) {
    e << YAML::Key << "collision" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "self" << YAML::Value << (c.self ? "true" : "false");
    e << YAML::Key << "clearance_m" << YAML::Value << exact_text(c.clearance);
    e << YAML::Key << "allow" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& [a, b] : c.allow) e << YAML::Flow << YAML::BeginSeq << a << b << YAML::EndSeq;
    e << YAML::EndSeq << YAML::Comment("adjacent links may touch anyway");
    e << YAML::Key << "detour_samples" << YAML::Value << c.detour_samples
      << YAML::Comment("stops tried where no single path clears the cell (0: none)");
    e << YAML::EndMap;
  } else {
    e << YAML::Newline << YAML::Comment("collision: off (no collision section and no solid obstacle)");
  }

  const TransferSettings& x = job.transfer;
  e << YAML::Key << "transfer" << YAML::Value << YAML::BeginMap;
  for_each_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    const T& v = x.*field.member;
    e << YAML::Key << field.name << YAML::Value;
    if constexpr (std::is_same_v<T, bool>)
      e << (v ? "true" : "false");
    else if constexpr (std::is_same_v<T, double>)
      e << exact_text(v);
    else if constexpr (std::is_enum_v<T>)
      e << to_string(v);
    else
      e << v;
  });
  e << YAML::Key << "refine_grid" << YAML::Value << job.refine_grid
    << YAML::Comment(job.refine_grid == 0 ? "tour refinement off" : "the tours' transfers re-timed on this grid");
  e << YAML::Key << "refine_knots" << YAML::Value << job.refine_knots
    << YAML::Comment(job.refine_knots == 0 ? "refined paths: the cubic"
                                           : "refined paths: cubic B-splines with this many interior knots");
  e << YAML::EndMap;

  const SequenceConfig& s = job.sequence;
  e << YAML::Key << "sequence" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "matrix" << YAML::Value << to_string(s.matrix);
  e << YAML::Key << "candidates" << YAML::Value << s.candidates;
  for_each_ga_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    if (field.scope != GaSettingScope::job) return;
    const T& v = s.ga.*field.member;
    e << YAML::Key << field.name << YAML::Value;
    if constexpr (std::is_same_v<T, double>)
      e << exact_text(v);
    else if constexpr (std::is_same_v<T, std::uint64_t>)
      e << std::to_string(v);
    else
      e << v;
  });
  e << YAML::EndMap;

  const OutputConfig& o = job.output;
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "dir" << YAML::Value << o.dir;
  e << YAML::Key << "cache" << YAML::Value << (o.cache_enabled() ? o.cache : std::string("none"));
  e << YAML::Key << "trajectory_rate" << YAML::Value << exact_text(o.trajectory_rate);
  e << YAML::Key << "export" << YAML::Value << YAML::Flow << o.exports;
  if (o.export_rate) e << YAML::Key << "export_rate" << YAML::Value << exact_text(*o.export_rate);
  e << YAML::EndMap;

  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace robotour
