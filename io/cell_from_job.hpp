#pragma once
// The robot cell of a job (solvers/collision/cell.hpp), built once: the obstacle planes and solids
// of the job file, the robot's link geometry from its URDF <collision> elements, the tool cylinder
// (robot.tool.radius_m) and the collision settings. Bad input throws InputError.
#include <optional>
#include <string>
#include <vector>

#include "io/job_file.hpp"
#include "io/urdf_loader.hpp"
#include "solvers/collision/cell_model.hpp"

namespace robotour {

// The URDF chain a job's robot section names (robot.model must be a URDF).
UrdfChainSpec urdf_chain_spec(const RobotConfig& robot);

// The tool as a cylinder named "tool" of `radius` from the flange to the tool tip, on the last
// body. `model` is the job's robot with the tool applied (its tip is the tool tip, `tool_offset`
// beyond the flange, in the flange frame); tool_offset must be nonzero.
LinkShape tool_link_shape(const RobotModel& model, const Vec3& tool_offset, double radius);

// What a cell needs of its robot besides the model: the URDF chain whose <collision> elements give
// the links' shapes (none: a preset, which has no geometry), the tool offset and the tool
// cylinder's radius (0: none), and what messages call the robot (robot.model).
struct CellRobot {
  std::optional<UrdfChainSpec> urdf;
  Vec3 tool_offset = Vec3::Zero();
  double tool_radius_m = 0.0;
  std::string source;
};
CellRobot cell_robot(const RobotConfig& robot);

// The cell of these planes and solid obstacles for `model`, as a job file's obstacles: and
// collision: sections give them: with settings.enabled off it holds the planes alone; on, the
// solids, the robot's link shapes and the tool cylinder, which check_collision_geometry must pass
// (its messages name `where`: the job file, or "argument" for the library's values).
Cell make_cell(std::vector<PlaneObstacle> planes, std::vector<CellObstacle> solids, const CollisionSettings& settings,
               const CellRobot& robot, const RobotModel& model, const std::string& where);

// The cell as the transfer solvers take it (see cell_model_from_job); InputError naming `where`
// for a shape the collision model refuses.
CellModel cell_model_of(const Cell& cell, const RobotModel& model, const std::string& where);

// The cell of `job` for `model` (the robot build_robot made of it). With collision off the cell
// holds the planes and nothing is read; with it on, the URDF's link shapes and the tool cylinder
// are added and check_collision_geometry must pass.
Cell cell_from_job(const JobConfig& job, const RobotModel& model);

// With collision on: InputError (naming `job_file`) when the robot has no collision geometry at
// all (a preset, or a URDF without <collision> elements), when a moving body carries none (naming
// its joint), or when collision.allow names a link that carries none. Does nothing with it off.
void check_collision_geometry(const Cell& cell, const RobotModel& model, const std::string& job_file,
                              const std::string& robot_source);

// Random configurations the allowed-collision matrix samples (the default of MoveIt's setup
// assistant): a link pair in contact in none of them is taken never to meet.
inline constexpr int kAllowedPairSamples = 10000;
// Their seed: fixed, so that every run and every rank checks the same pairs (and keys).
inline constexpr unsigned kAllowedPairSeed = 1;

// The cell as the transfer solvers take it: the planes and, when the cell checks collision, the
// collision model built once with its allowed-collision matrix (InputError for a shape the model
// refuses).
CellModel cell_model_from_job(const JobConfig& job, const RobotModel& model);

}  // namespace robotour
