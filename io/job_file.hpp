#pragma once
// The job file (docs/formats.md): a YAML description of one planning job, parsed strictly (unknown
// keys, wrong types, out-of-range values are InputErrors naming the key path and line) into a
// JobConfig with every default filled in. The defaults live in one place: the member
// initialisers below (and TransferSettings' in solvers/transfer/transfer_types.hpp, GaSettings' in
// solvers/tour/ga/ga_settings.hpp). describe_job()
// renders the effective configuration back as YAML for `robotour validate`.
//
// Paths: every path in a JobConfig is absolute. Paths in the file are relative to the job file;
// the default output.dir is out/<name> relative to the current directory.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "solvers/collision/cell.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/tour/ga/ga_settings.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

inline constexpr std::array<const char*, 4> kIkBranchNames = {"front_up", "front_down", "back_up",
                                                              "back_down"};

// Minimum distance between two task points; closer ones are the same point entered twice.
inline constexpr double kDuplicatePointDistance = 1e-9;

// The finest refine grid (transfer.refine_grid): the grid field's own bound (a typo such as 1e6
// would otherwise cost minutes per transfer of the tour).
inline constexpr int kMaxRefineGrid = 10000;

// A tour visits at least this many points (one point has no transfer to time).
inline constexpr int kMinTaskPoints = 2;

struct RobotConfig {
  std::string model;     // preset name, or absolute path of a .urdf file
  bool is_urdf() const;  // model names a .urdf file (else a preset)
  // URDF only: the chain from base_link to tip_link and its three positioning joints (empty =
  // let the URDF loader choose); every other joint is locked at the value given (default 0).
  std::string base_link, tip_link;
  std::vector<std::string> joints;
  std::map<std::string, double> locked;  // joint name → position (rad or m)
  // Overrides of the model's own values (nullopt: keep the model's).
  // Per-joint overrides: one value per joint of the robot (checked when the model is built).
  std::optional<JointVec> torque_limits;                                // N·m, > 0
  std::optional<JointVec> velocity_limits;                              // rad/s, > 0
  std::optional<std::vector<std::array<double, 2>>> position_limits;    // [lo, hi] rad, lo < hi
  std::optional<JointVec> viscous;                                      // N·m·s/rad, >= 0
  std::optional<JointVec> coulomb;                                      // N·m, >= 0
  double payload = 0.0;                                                 // kg at the tip, >= 0
  // robot.tool: the tool tip's offset from the flange (the model's own tip), in the flange frame
  // (the last joint's frame, whose z axis is the tool's approach axis), m. {length_m: L} is
  // (0, 0, L). Nonzero: the model's tip becomes the tool tip and the obstacle planes keep the
  // flange out too (engine/pipeline/job_plan.cpp). The payload sits at the tool tip.
  Vec3 tool_offset = Vec3::Zero();
  bool tool_as_length = false;  // written as {length_m: ...} (for describe_job)
  // robot.tool.radius_m: > 0 makes the tool a collision cylinder of this radius from the flange to
  // the tool tip, on the last body (io/cell_from_job.hpp); 0: the tool has no collision shape.
  double tool_radius_m = 0.0;
};

enum class TourKind { closed, open };
const char* to_string(TourKind k);

// Where the tour starts. A closed tour visits every point anyway, so a start point only fixes
// where its listing begins; an open tour starts there. "home": the tour starts and (closed)
// ends at the robot's home configuration q = 0.
struct TourStart {
  enum class Kind { free, point, home } kind = Kind::free;
  int point = 0;  // 0-based task point index (Kind::point)
};

// Which IK branches give the configurations of a point: `all` = every solution the IK finds
// (the four elbow-family branches, or every distinct numerical solution of another chain). The
// names are those of the arm (the first three joints); a six-axis arm's branch names extend them
// (front_up_flip, ...), and a listed arm branch allows every wrist branch of it.
struct IkSelection {
  bool all = false;
  std::vector<std::string> branches{"front_up"};  // with all: the four branch names
  bool allows(const std::string& branch) const;
  static IkSelection every();  // task.ik: all
};

// task.tool_rotation: the sampled rotations of the tool about its approach axis at a point
// (six-axis arms; docs/formats.md). Either a step over [min_deg, max_deg] (a whole turn by
// default: 0, 30, ..., 330) or an explicit list of angles. 0° puts the flange x axis nearest the
// world x axis (world y when the approach axis is within 30° of x).
struct ToolRotation {
  double step_deg = 30.0;             // > 0, <= 360
  double min_deg = 0.0, max_deg = 360.0;  // min < max, max − min <= 360
  std::vector<double> angles_deg;     // non-empty: exactly these angles (step and range unused)
  // The angles in degrees, ascending as written: with a step, min, min + step, ... up to max
  // (max itself left out when the range is a whole turn, where it is min again).
  std::vector<double> angles() const;
};
// At most this many rotations per point: each one is a configuration per IK branch, and 360
// (every degree) already makes a GTSP far beyond what the transfer matrix can hold.
inline constexpr int kMaxToolRotations = 360;
// Why `angle` (degrees, written `text`) cannot join the listed tool rotations `earlier`: outside
// [-360, 360], or the same rotation as one of them (angles a whole turn apart are one); empty when
// it can. The job file and the library's plan_tour both check their angles by it.
std::string tool_angle_problem(double angle, const std::string& text, const std::vector<double>& earlier);

// Default task.plane_tolerance: CAD exports round coordinates to micrometres, which puts a point
// meant to lie on a plane up to ~1e-6 m off it; ten times that still reads as "on the plane" and
// is far below any drilling or welding accuracy.
inline constexpr double kDefaultPlaneTolerance = 1e-5;  // m
// Its upper bound: a larger "tolerance" would silently move task points by a visible amount.
inline constexpr double kMaxPlaneTolerance = 1e-3;  // m

struct TaskConfig {
  std::vector<Vec3> points;  // metres, world frame; at least 2, pairwise ≥ 1e-9 m apart
  // A point within this distance of an obstacle plane (either side) counts as on it and is
  // projected onto it before IK; one beyond a plane by more is an input error (engine/pipeline/job_plan).
  double plane_tolerance = kDefaultPlaneTolerance;
  std::string points_file;   // absolute path of the CSV, empty when inline
  TourKind tour = TourKind::closed;
  TourStart start;
  IkSelection ik;
  // The tool axis at each point: the surface normal, pointing out of the surface (the tool
  // approaches along −n). From the points CSV's nx,ny,nz columns (unit, one per point, empty
  // otherwise), else task.normal, else the obstacle plane the point lies on (engine/pipeline/job_plan.cpp).
  std::vector<Vec3> normals;
  std::optional<Vec3> normal;  // task.normal, unit
  ToolRotation tool_rotation;
  // task.standoff_m: the tour visits each point with the tool tip this far out along its surface
  // normal (engine/pipeline/job_plan.cpp), m, >= 0.
  double standoff_m = 0.0;
};
// Larger standoffs are a unit mistake (millimetres written as metres), not a tool clearance.
inline constexpr double kMaxStandoff = 1.0;  // m

// A solid obstacle (box, cylinder, sphere or STL mesh) as the job file gives it: the cell's
// obstacle (shape with any scale applied, world pose) and, for describe_job, what was written.
struct JobSolid {
  CellObstacle obstacle;
  Vec3 xyz = Vec3::Zero(), rpy = Vec3::Zero();  // pose.xyz (m), pose.rpy (rad, URDF convention)
  std::string mesh_file;                        // mesh: absolute path of the STL file
  double mesh_scale = 1.0;                      // mesh: the scale applied to the file's vertices
};

// How many transfers a job solves (docs/sequencer.md): `dense` all n² directed pairs, `sparse` only
// K candidate successors per configuration (plus the edges a tour still needs, on demand),
// `automatic` sparse above kSparseAutoPoints points.
enum class MatrixMode { dense, sparse, automatic };
const char* to_string(MatrixMode m);
// The mode a job of `points` task points runs in: `automatic` resolved by size, the others as given.
MatrixMode resolve_matrix_mode(MatrixMode m, int points);
// Above this many points `auto` goes sparse: 250 points are 62,250 directed pairs, about half an
// hour of CPU at ~30 ms per pair, where the K-candidate matrix needs ~1/25 of that.
inline constexpr int kSparseAutoPoints = 250;
// Candidate successors per configuration in sparse mode: 8 keeps the min_time tours of the
// 100/200-point plane tasks within 0.3 % of the dense ones (bench/RESULTS.md, "sparse matrix").
inline constexpr int kDefaultCandidates = 8;
// Their bound (sequence.candidates): a matrix with more successors per configuration is no longer sparse.
inline constexpr int kMaxCandidates = 1000;

struct SequenceConfig {
  MatrixMode matrix = MatrixMode::automatic;
  int candidates = kDefaultCandidates;  // K, sparse mode only; must be < the number of points
  // The GA's settings with GaSettings' defaults: a job file sets those of scope job in the table
  // solvers/tour/ga/ga_fields.hpp (sequence.islands, ...), the others keep their defaults.
  GaSettings ga;
};

struct OutputConfig {
  std::string dir;                 // absolute; default <cwd>/out/<name>
  std::string cache;               // absolute path of the transfer cache; empty = disabled ("none")
  double trajectory_rate = 500.0;  // Hz, > 0
  // Controller exports of the min_time tour written into <dir>/export/ (docs/exports.md): any of
  // "ros2", "urscript", "csv", each once; export_rate (Hz) for all of them, else each format's own.
  std::vector<std::string> exports;
  std::optional<double> export_rate;
  bool cache_enabled() const { return !cache.empty(); }
};

struct JobConfig {
  std::string name;
  std::string job_file;  // absolute path of the file this was parsed from (empty: default_job)
  RobotConfig robot;
  TaskConfig task;
  std::vector<PlaneObstacle> obstacles;  // the obstacle planes; normals are unit
  std::vector<JobSolid> solids;          // the solid obstacles, in the order of the file
  // The collision section; enabled when the section or any solid obstacle is present.
  CollisionSettings collision;
  TransferSettings transfer;
  // transfer.refine_grid (docs/tour_refinement.md): after sequencing, the tours' transfers are
  // re-timed on this finer grid and the min_time tour re-sequenced on the refined times; 0 = off.
  // Not a TransferSettings field: the matrix and its cache keys do not depend on it.
  int refine_grid = 0;
  // transfer.refine_knots (docs/path_optimisers.md, "The richer path family"): the refinement
  // also tries the cubic B-spline with this many interior knots for each transfer it re-times,
  // started from the matrix's cubic; 0 = the cubic only (the sharp grid alone). Like refine_grid
  // not a TransferSettings field; part of the refined transfers' cache key.
  int refine_knots = 0;
  SequenceConfig sequence;
  OutputConfig output;
};

// ---- One rule per value ----
// Each function below says why a value cannot be what it is (empty: it can), in the job file's
// words. The job file reports the reason with the file, line and key; the library's plan_tour with
// the argument's name; so both refuse the same values for the same reason. `text`: the value as
// it was written (the job file's scalar, the argument printed).
std::string integer_range_problem(long long value, long long min, long long max, const std::string& text);
// task.points: at least kMinTaskPoints (point_count_problem), pairwise kDuplicatePointDistance apart.
std::string point_count_problem(std::size_t points);
std::string distinct_points_problem(const std::vector<Vec3>& points);
// task.start as a point: a 0-based index of one of `points`.
std::string start_point_problem(long long index, std::size_t points, const std::string& text);
// One entry of task.ik, after the branches `earlier` in the same list.
std::string ik_branch_problem(const std::string& name, const std::vector<std::string>& earlier);
std::string plane_tolerance_problem(double tolerance, const std::string& text);  // task.plane_tolerance
std::string standoff_problem(double standoff, const std::string& text);          // task.standoff_m
// task.tool_rotation.angles_deg: how many angles a list may hold; `found` says what was given.
std::string tool_angle_count_problem(std::size_t count, const std::string& found);
// task.tool_rotation as a step over [min_deg, max_deg]: the step (min_deg and max_deg are angles,
// tool_angle_problem), the range, then how many rotations they give.
std::string tool_step_problem(double step_deg, const std::string& text);
std::string tool_range_problem(double min_deg, double max_deg);
std::string tool_step_count_problem(const ToolRotation& rotation);
// transfer.refine_grid, against the transfer grid `grid` (named `grid_key` in the message).
std::string refine_grid_problem(long long refine_grid, int grid, const std::string& grid_key, const std::string& text);
// transfer.refine_knots: 0..kMaxInteriorKnots; above 0 only with the refine grid `refine_grid`
// (named `refine_grid_key`) on and a multiple of the knots + 1 (the knots are nodes of the fine
// grid), and outside a robot cell (`collision`: the cell's check certifies cubics only).
std::string refine_knots_problem(long long knots, int refine_grid, bool collision, const std::string& refine_grid_key,
                                 const std::string& text);
// sequence.candidates alone, then against the points of a job in `matrix` mode (the message
// points to `matrix_key` for the dense alternative).
std::string candidates_problem(long long candidates, const std::string& text);
std::string sparse_candidates_problem(int candidates, int points, MatrixMode matrix, const std::string& matrix_key);
// sequence.matrix: dense, sparse or auto; matrix_mode_from_string gives the mode of a name
// without a problem.
std::string matrix_mode_problem(const std::string& name);
MatrixMode matrix_mode_from_string(const std::string& name);
// An obstacle plane's normal (any length, not zero), and the unit normal the plane keeps: an
// already-unit one bit for bit, so a described job reads back identical.
std::string plane_normal_problem(const Vec3& normal);
Vec3 unit_plane_normal(const Vec3& normal);
// The robot cell's values: a solid obstacle's (obstacles: box, cylinder, sphere, mesh), the
// collision section's and the tool cylinder's (robot.tool.radius_m). The job file and the library's
// robot cell (Obstacles::cell) both check them by these.
std::string finite_problem(double value, const std::string& text);    // any number of a pose (xyz, rpy)
std::string positive_problem(double value, const std::string& text);  // a radius, length or mesh scale
// Any number that may be zero but not below: a plane's clearance, friction, the payload, and the
// first rule of plane_tolerance_problem, standoff_problem and clearance_problem.
std::string nonnegative_problem(double value, const std::string& text);
std::string edge_length_problem(double value, const std::string& text);  // box size[i]
std::string stl_file_problem(const std::string& path);                    // mesh file (absolute path): a file
// A collision clearance above this is a unit mistake (millimetres written as metres): no cell keeps
// the arm a metre away from everything.
inline constexpr double kMaxClearance = 1.0;  // m
std::string clearance_problem(double clearance, const std::string& text);  // collision.clearance_m
// Each detour sample costs collision checks on every pair no single path clears; more than this
// would be a typo, not a search.
inline constexpr int kMaxDetourSamples = 1000;
std::string detour_samples_problem(long long samples, const std::string& text);  // collision.detour_samples
// One pair of collision.allow, after the pairs `earlier` of the same list.
std::string allow_pair_problem(const std::string& first, const std::string& second,
                               const std::vector<std::pair<std::string, std::string>>& earlier);
// robot.tool.radius_m: > 0, on a tool of nonzero offset (the cylinder runs from the flange to the tip).
std::string tool_radius_problem(double radius, const Vec3& tool_offset, const std::string& text);
// A mesh obstacle's shape: the STL file read at `scale` (io/stl_reader.hpp), with a warning naming
// `where` and `key` when the mesh is open.
std::shared_ptr<const TriangleMesh> read_solid_mesh(const std::string& file, double scale, const std::string& where,
                                                    const std::string& key);
// What messages and the report call a solid: "obstacles[2] box", "obstacles[0] mesh panel.stl"
// (`entry` the list entry, `kind` box, cylinder, sphere or mesh, `mesh_file` empty for the others).
std::string solid_name(const std::string& entry, const std::string& kind, const std::string& mesh_file);
// task.normal: a direction, not zero; made unit as unit_task_normal does (a unit one bit for bit).
std::string task_normal_problem(const Vec3& normal);
Vec3 unit_task_normal(const Vec3& normal);
// The bounds of the numeric fields of the setting tables: a GA field (solvers/tour/ga/ga_fields.hpp;
// its minimum inclusive or not, `above_max` the words for too large) and a transfer field
// (solvers/transfer/transfer_fields.hpp; its minimum exclusive, an infinite maximum: none).
std::string ga_number_problem(double value, double min, bool min_inclusive, double max, const char* above_max,
                              const std::string& text);
std::string transfer_number_problem(double value, double min, double max, const std::string& text);
// The value of one field of those tables: integers within [min, max], numbers as above, anything
// else (booleans, the optimiser, the seed) takes every value the type holds.
template <class Field, class V>
std::string ga_setting_problem(const Field& field, V value, const std::string& text) {
  using T = typename Field::type;
  if constexpr (std::is_same_v<T, int>)
    return integer_range_problem(static_cast<long long>(value), field.min, field.max, text);
  else if constexpr (std::is_same_v<T, double>)
    return ga_number_problem(value, field.min, field.min_inclusive, field.max, field.above_max, text);
  else
    return {};
}
template <class Field, class V>
std::string transfer_setting_problem(const Field& field, V value, const std::string& text) {
  using T = typename Field::type;
  if constexpr (std::is_same_v<T, int>)
    return integer_range_problem(static_cast<long long>(value), field.min, field.max, text);
  else if constexpr (std::is_same_v<T, double>)
    return transfer_number_problem(value, field.min, field.max, text);
  else
    return {};
}
// sequence.migrants against sequence.population (GA settings checked field by field first).
std::string migrants_problem(const GaSettings& ga);

// The defaults of every optional key (name, robot.model and task.points still unset).
JobConfig default_job();
// The default cache location: $XDG_CACHE_HOME/robotour/transfers.h5, ~/.cache when unset.
std::string default_cache_path();

// Throws InputError(file, "key.path (line L)", "expected ..., found ...") for any problem.
JobConfig parse_job_file(const std::string& path);
// The effective configuration as YAML (parseable again by parse_job_file).
std::string describe_job(const JobConfig& job);

}  // namespace robotour
