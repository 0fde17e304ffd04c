#pragma once
// robotour as a library: value types in, results out (docs/python.md, "The C++ API"). It is the only
// public header of the installed package (find_package(robotour), target robotour::robotour); it needs
// Eigen and the standard library only. Every default left unset here is the command line's, so a
// call with default settings gives what the same `robotour` command prints, bit for bit.
//
// Errors are robotour::api::Error, carrying the message and exit code the command line would
// print and return (2 bad input, 3 infeasible, 4 interrupted, 1 internal).
#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

namespace robotour::api {

// The command line's exit codes (docs/cli.md).
enum ExitCode : int { kOk = 0, kInternal = 1, kBadInput = 2, kInfeasible = 3, kInterrupted = 4 };

class Error : public std::runtime_error {
 public:
  Error(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

struct IkSolution {
  std::string branch;  // front_up, ..., or front_up_noflip, ... for a six-axis arm
  Eigen::VectorXd q;
};

// A robot model: a preset, a URDF chain or a job's robot (with the job's bounds, friction,
// payload and tool). Cheap to copy (the model is shared and never changed).
class Robot {
 public:
  explicit Robot(const std::string& preset);  // elbow3, puma560, puma560_6dof
  // joints: the moving joints, base to tip (empty: the first three revolute ones, docs/robots.md);
  // tool_offset: the tool tip in the flange frame (zero: no tool); the flange then stays guarded.
  // tool_radius: > 0 makes the tool a collision cylinder of this radius in a robot cell
  // (robot.tool.radius_m; Obstacles::cell), 0: the tool has no shape.
  static Robot from_urdf(const std::string& path, const std::string& base_link = "", const std::string& tip_link = "",
                         const Eigen::Vector3d& tool_offset = Eigen::Vector3d::Zero(),
                         const std::vector<std::string>& joints = {}, double tool_radius = 0.0);
  static Robot from_job(const std::string& job_path);
  static std::vector<std::string> presets();

  std::string name() const;
  int dof() const;
  std::vector<std::string> joint_names() const;
  Eigen::VectorXd torque_limits() const;
  Eigen::VectorXd velocity_limits() const;
  Eigen::VectorXd lower() const;  // joint position limits, rad
  Eigen::VectorXd upper() const;

  Eigen::Vector3d fk(const Eigen::VectorXd& q) const;  // the tool tip in the world
  Eigen::Matrix3d flange_rotation(const Eigen::VectorXd& q) const;
  // Tool-point IK (three-joint arms): every branch that reaches `tip` within the joint limits.
  std::vector<IkSolution> ik(const Eigen::Vector3d& tip) const;
  // Pose IK (six or more joints): the tip and the flange rotation.
  std::vector<IkSolution> ik(const Eigen::Vector3d& tip, const Eigen::Matrix3d& flange_rotation) const;
  // Motor torques (friction included) of the motion (q, qd, qdd).
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const;
  Eigen::VectorXd gravity_torques(const Eigen::VectorXd& q) const;
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;

  // The library's own: Impl is complete in api/api_internal.hpp only.
  struct Impl;
  explicit Robot(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

// Keeps the tool tip (and a tool's flange) on the side opposite to `normal`, `clearance` away.
struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // need not be unit; made unit
  double clearance = 0.0;
};

// The solid obstacles of a robot cell, as a job file's obstacles: list gives them (docs/formats.md):
// each keeps the whole arm and the tool out, collision.clearance_m away. Their pose: xyz (m) and
// rpy (rad, URDF's roll-pitch-yaw) from the solid's own frame to the world.
struct Box {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // edge lengths, m, centred on the solid's origin
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
};
struct Cylinder {
  double radius = 0.0, length = 0.0;  // m, the length along the local z axis, centred
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
};
struct Sphere {
  double radius = 0.0;  // m
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
};
struct Mesh {
  std::string file;    // an STL file (ASCII or binary); relative: to the current directory
  double scale = 1.0;  // applied to the file's vertices (0.001: a file in millimetres)
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
};
using Solid = std::variant<Box, Cylinder, Sphere, Mesh>;

// A job file's collision: section; unset: its defaults (docs/collision.md).
struct CollisionSettings {
  std::optional<bool> self;            // non-adjacent links of the arm must not touch
  std::optional<double> clearance_m;   // m: least distance between the arm (links, tool) and any solid
  std::vector<std::pair<std::string, std::string>> allow;  // further link pairs that may touch
  std::optional<int> detour_samples;   // stops tried for a pair no single path clears (0: no detours)
};

// What a transfer must avoid: planes, or a whole robot cell (planes, solids, self-collision).
class Obstacles {
 public:
  Obstacles();  // none
  explicit Obstacles(const std::vector<Plane>& planes);
  // The job's cell, built for the job's robot (pass Robot::from_job of the same file).
  static Obstacles from_job(const std::string& job_path);
  // A robot cell from values, as a job file's obstacles: and collision: sections give it, for
  // `robot` (its URDF's <collision> elements and its tool cylinder are the arm's shapes; the cell
  // then takes this robot only). Collision checking is on when `collision` is given or any solid
  // is; each value is checked by the job file's rule, in its words, naming the argument
  // (solids[1].radius, collision.clearance_m, ...).
  static Obstacles cell(const Robot& robot, const std::vector<Plane>& planes, const std::vector<Solid>& solids,
                        const std::optional<CollisionSettings>& collision = std::nullopt);
  std::vector<Plane> planes() const;
  bool checks_collision() const;  // solid obstacles or self-collision

  // The library's own: Impl is complete in api/api_internal.hpp only.
  struct Impl;
  explicit Obstacles(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

// The transfer solver's settings; unset: the command line's default (docs/transfer.md).
struct TransferSettings {
  std::optional<int> grid;               // TOPP-RA intervals N
  std::optional<bool> optimize_path;     // false: the straight joint line only
  std::optional<int> starts;
  std::optional<int> check_factor;       // verification grid = check_factor × grid
  std::optional<double> tolerance;
  std::optional<int> max_iterations;
  std::optional<std::string> optimizer;  // slsqp (the one path optimiser, docs/path_optimisers.md)
  std::optional<double> start_tolerance;
  std::optional<double> same_basin_distance;
};

// Tour refinement's re-timing of one transfer, as `robotour transfer --refine-grid G --refine-knots K`
// (docs/tour_refinement.md): the solved path re-timed on a sharper grid and, with knots > 0, the
// richer path family tried from it (docs/path_optimisers.md, "The richer path family"). Each value
// goes by the job file's rule for transfer.refine_grid and transfer.refine_knots, in its words.
struct RefineSettings {
  int grid = 0;   // 0 (off) or a grid finer than the transfer grid
  int knots = 0;  // the richer path's interior knots, 0..3 (0: the cubic only); > 0 needs `grid`, a
                  // multiple of knots + 1, and no robot cell (its check certifies cubics only)
};

// A trajectory sampled in time: one row per sample, one column per joint (tip: x, y, z).
struct Trajectory {
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, qdd, tau, tip;
  // A tour's: the transfer (0-based position in the tour) of each sample; one transfer's: empty.
  std::vector<int> segment;
};

// One solved, verified transfer between two configurations at rest.
class Transfer {
 public:
  double time = 0;           // verified α·T, s (+inf: infeasible)
  double straight_time = 0;  // the verified straight joint line's time, s
  Eigen::VectorXd slopes;    // Hermite end slopes (ra, rb), 2·dof values (a detour: its first leg's)
  // A detour in a robot cell: the stop between the legs and the second leg's slopes (empty: none).
  Eigen::VectorXd via, via_slopes;
  std::string status;        // optimal, straight, fallback, infeasible, degenerate
  std::string message;
  int iterations = 0, evaluations = 0;
  double solve_seconds = 0, path_length = 0, angular_travel = 0;
  double alpha = 1, max_torque_ratio = 0, max_velocity_ratio = 0;  // certification figures
  int grid = 0, check_factor = 0;                                   // the settings used
  // The path's interior knots: 0 the cubic (slopes: its 2·dof end slopes), k > 0 the cubic
  // B-spline with k interior knots (slopes: its (2 + k)·dof parameters).
  int interior_knots = 0;
  Eigen::VectorXd qa, qb;
  // With RefineSettings::grid: this transfer re-timed as tour refinement re-times it (its time,
  // slopes, grid and interior_knots; sampleable), the CLI's `refined` object; null without.
  std::shared_ptr<const Transfer> refined;
  // A refined transfer: the sharp grid (or the richer path) verified faster and was kept; false:
  // it is the transfer as solved, on its own grid.
  bool kept = false;

  bool feasible() const { return status != "infeasible"; }
  // The verified trajectory at t = 0, 1/rate, ... and exactly `time`; Error (2) for an
  // infeasible transfer or a non-positive rate.
  Trajectory sample(double rate_hz) const;

  struct Context;
  std::shared_ptr<const Context> context;  // what sample() needs (robot, settings)
};

Transfer solve_transfer(const Robot& robot, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                        const Obstacles& obstacles = Obstacles(), const TransferSettings& settings = {},
                        const RefineSettings& refine = {});

// The content-addressed transfer cache of docs/cache.md (shared with `robotour matrix/run`).
class Cache {
 public:
  explicit Cache(const std::string& path);  // opens or creates
  ~Cache();
  Cache(Cache&&) noexcept;
  Cache& operator=(Cache&&) noexcept;
  std::size_t entries() const;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct MatrixOptions {
  // clusters[i]: the task point of configuration i (pairs within one are not solved, +inf);
  // empty: every configuration its own point.
  std::vector<int> clusters;
  int threads = 0;            // 0: all cores
  Cache* cache = nullptr;     // none: nothing kept
  bool progress = false;      // the progress line on stderr
  // Install the command line's SIGINT/SIGTERM handlers for the call: the first signal finishes
  // the batch in flight, caches it and ends the call with Error(kInterrupted).
  bool handle_signals = false;
};

struct MatrixResult {
  Eigen::MatrixXd time;  // time(a, b) of a → b, s; 0 on the diagonal, +inf infeasible or within a cluster
  std::size_t solved = 0, from_cache = 0, failed = 0;
  double seconds = 0;
};

MatrixResult solve_matrix(const Robot& robot, const std::vector<Eigen::VectorXd>& configurations,
                          const Obstacles& obstacles = Obstacles(), const TransferSettings& settings = {},
                          const MatrixOptions& options = {});

// The sequencer (island GA, Held–Karp for few clusters) on any cost matrix.
struct SequenceOptions {
  std::vector<int> clusters;      // node → cluster; empty: one node per cluster (plain TSP)
  bool closed = true;
  int start = -1;                 // fixed first cluster, −1: free
  std::uint64_t seed = 1;
  std::optional<double> time_limit;  // s; unset: the command line's
  std::optional<int> generations;
  std::optional<int> stall_generations;
  int threads = 0;
  bool progress = false;          // the best cost after every GA epoch on stderr
  bool handle_signals = false;    // as MatrixOptions::handle_signals (the GA stops at its next epoch)
};

struct SequenceResult {
  std::vector<int> order;  // clusters in visiting order
  std::vector<int> nodes;  // the node chosen at each position
  double cost = 0;
  std::string stop_reason;
  int generations = 0;
  double seconds = 0;
};

// Dense costs (+inf: forbidden arc; the diagonal is ignored).
SequenceResult sequence(const Eigen::MatrixXd& cost, const SequenceOptions& options = {});
// Sparse costs: the listed arcs (from, to, cost) of n nodes; every other arc is forbidden.
SequenceResult sequence(int n, const std::vector<std::tuple<int, int, double>>& arcs, const SequenceOptions& options = {});

// A TSPLIB / GTSPLIB instance as `robotour tsp` reads it: its full cost matrix and clusters.
struct TsplibProblem {
  std::string name, type;
  Eigen::MatrixXd cost;
  std::vector<int> clusters;  // empty unless GTSP
};
TsplibProblem read_tsplib(const std::string& path);

// ---- Tours: plan_tour ----

// A GA setting's value: an integer (counts, the seed, which takes [0, 2^64)) or a number.
using GaValue = std::variant<long long, std::uint64_t, double>;

// What a tour plan needs besides the robot, the points and the obstacles: a job file's task:,
// sequence: and transfer: keys (docs/formats.md). Every default is the job file's, so
// plan_tour(Robot::from_job(job), the job's points, its obstacles, these settings) plans the
// tours `robotour run job` reports, bit for bit.
struct PlanSettings {
  std::string name = "plan_tour";  // the job's name (a job file's name): what export_tour's file headers print
  TransferSettings transfer;
  int refine_grid = 0;        // transfer.refine_grid: re-time the tours on this sharp grid; 0: off
  int refine_knots = 0;       // transfer.refine_knots: the refinement also tries the richer path (RefineSettings::knots)
  bool closed = true;         // task.tour: back to the first point (true) or open
  int start = -1;             // task.start: the first point (0-based); −1: free
  bool start_home = false;    // task.start: home (q = 0 joins as the last point; points only)
  // task.ik: the IK branches a point's configurations come from (front_up, front_down, back_up,
  // back_down; a six-axis arm's wrist branches follow theirs); empty: front_up; {"all"}: every one.
  std::vector<std::string> ik;
  // The surface normal at each point, out of the surface (the tool approaches along −n), any
  // length: task points with normals (a points CSV's x,y,z,nx,ny,nz), one per point. Empty:
  // `normal` (task.normal) at every point, else minus the normal of the obstacle plane the point
  // lies on. A six-axis arm takes its tool axis from them, any arm its standoff.
  std::vector<Eigen::Vector3d> normals;
  std::optional<Eigen::Vector3d> normal;
  // Six-axis arms: the tool rotations about the approach axis, degrees (task.tool_rotation): the
  // angles themselves (its angles_deg), or else a step over [min, max] (step_deg, min_deg, max_deg;
  // unset: the job file's 30 over 0..360, that is 0, 30, ..., 330).
  std::vector<double> tool_rotation_deg;
  std::optional<double> tool_rotation_step_deg, tool_rotation_min_deg, tool_rotation_max_deg;
  double standoff_m = 0.0;        // task.standoff_m, m: each point visited this far out along its normal
  double plane_tolerance = 1e-5;  // task.plane_tolerance (its default), m: a point this near a plane is put on it
  std::string matrix = "auto";    // sequence.matrix: auto, dense or sparse
  std::optional<int> candidates;  // sequence.candidates: K successors per configuration (sparse)
  // The GA's settings by their job-file keys (sequence.<key>, docs/formats.md; ga_keys() lists
  // them), e.g. ga["generations"] = 500, ga["time_limit"] = 5.0, ga["seed"] = 7; unset: the job
  // file's defaults. Each value goes by the job file's rule for its key, in its words, and a key
  // ga_keys() does not list is an Error (2).
  std::map<std::string, GaValue> ga;
  static std::vector<std::string> ga_keys();  // in the job file's order
  int threads = 0;                   // 0: all cores
  bool progress = false;             // the progress lines on stderr
  bool handle_signals = false;       // as MatrixOptions::handle_signals
};

// One tour, timed on the plan's verified transfers.
struct Tour {
  std::string method;                  // min_time, min_distance or min_angle
  std::vector<int> order;              // points in visiting order, 0-based
  std::vector<int> configurations;     // the configuration (Plan::configurations) at each position
  std::vector<double> transfer_times;  // s; closed: one per point (the last back to the first); open: one fewer
  double time = 0;                     // s, their sum (+inf: the tour uses an infeasible transfer)
  double path_length = 0;              // m, the tool tip's
  double angular_travel = 0;           // rad, summed over the joints
};

// The tours of one plan: the minimum-time tour and the source paper's two baselines (the shortest
// tool-tip path, the least joint travel), all timed on the same verified transfers.
class Plan {
 public:
  Tour min_time, min_distance, min_angle;
  // The nodes: every configuration (IK branch) of every point; point_of[i] is configuration i's
  // point, branch[i] its name. With start_home the home pose is the last, at point points.size() − 1.
  std::vector<Eigen::VectorXd> configurations;
  std::vector<int> point_of;
  std::vector<std::string> branch;
  std::vector<Eigen::Vector3d> points;  // as planned: moved onto the planes they lie on, then out by the standoff
  bool sparse = false;                  // the matrix held the candidate pairs only (docs/sequencer.md)
  std::size_t transfers = 0, solved = 0, from_cache = 0, infeasible = 0;  // the matrix's pairs
  std::string stop_reason;              // the min_time GA's
  int generations = 0;
  double lower_bound = 0;               // s, below every tour's time (−inf: none computed)
  double seconds = 0;                   // wall time

  const Tour& tour(const std::string& method) const;  // Error (2) for another name
  // Whether the plan holds the transfer a → b (configuration indices; a sparse plan holds the
  // candidate pairs and those its tours needed).
  bool holds(int a, int b) const;
  // The held transfer a → b, sampleable; Error (2) for a pair the plan does not hold.
  Transfer transfer(int a, int b) const;
  // time(a, b) of every pair: 0 on the diagonal, +inf infeasible or within one point, NaN not held.
  Eigen::MatrixXd time_matrix() const;
  // A tour's verified trajectory at `rate_hz`, its transfers back to back (t from the tour's start,
  // `segment` the transfer of each sample): the trajectory.csv of `robotour run` for min_time.
  // Error (3) for a tour with an infeasible transfer, (2) for one the plan cannot time.
  Trajectory sample(const Tour& tour, double rate_hz) const;
  // One of the plan's tours (min_time, min_distance or min_angle) written to `path` for a robot
  // controller, as a job's output.export writes it (docs/exports.md): format ros2 (a
  // JointTrajectory as YAML), urscript (a servoj program, six-joint UR arms) or csv
  // (trajectory.csv's columns), sampled at rate_hz (unset: 500 Hz, urscript the UR controller's
  // rate). The file equals what `robotour run` writes for the same job; returns `path`.
  std::string export_tour(const std::string& format, const std::string& path, const std::string& tour = "min_time",
                          std::optional<double> rate_hz = std::nullopt) const;

  struct Impl;
  std::shared_ptr<const Impl> impl;  // the engine's record of the plan (what the methods read)
};

// The tours over task points: every allowed IK configuration of each, the transfer matrix
// between them (dense, or sparse candidates for many points, as settings.matrix says), the GA and
// the baselines, each transfer a tour needs solved exactly. The cache keeps and reuses transfers.
Plan plan_tour(const Robot& robot, const std::vector<Eigen::Vector3d>& points, const Obstacles& obstacles = Obstacles(),
               const PlanSettings& settings = {}, Cache* cache = nullptr);
// The tours over given configurations: clusters[i] is configuration i's point (ids 0..m−1, the
// tour visits each point once through one of its configurations; empty: each its own point). A
// point's position (for min_distance) is the tool tip of its first configuration. settings.ik,
// normals, normal, tool_rotation_deg, standoff_m, plane_tolerance and start_home do not apply.
Plan plan_tour(const Robot& robot, const std::vector<Eigen::VectorXd>& configurations, const std::vector<int>& clusters,
               const Obstacles& obstacles = Obstacles(), const PlanSettings& settings = {}, Cache* cache = nullptr);

// A whole job, as `robotour run JOB` (or `matrix`, `sequence`).
struct RunOptions {
  std::string stage = "run";       // run | matrix | sequence
  std::optional<int> threads;
  std::optional<std::string> out;  // output folder instead of the job's output.dir
  std::optional<std::string> cache;  // a path, or "none"
  std::optional<std::uint64_t> seed;
  bool progress = false;
};

struct RunSummary {
  std::string out_dir;       // absolute
  std::string summary_json;  // summary.json's content (empty for the matrix stage)
};

RunSummary run_job(const std::string& job_path, const RunOptions& options = {});

// The engine's log lines (stdout; the CLI's --log-level): trace, debug, info (the default), warn,
// error, critical or off.
void set_log_level(const std::string& level);

}  // namespace robotour::api
