#pragma once
// A job file turned into everything the pipeline needs: the robot model (preset or URDF, with the
// job's overrides), the task points, solver and GA settings, and the resolved output locations.
// A job file becomes one through the library API (load_job_plan, api/pipeline.hpp); the parts
// here are the engine's, which that path and plan_tour share.
#include <optional>
#include <string>
#include <vector>

#include "engine/output/tour_export.hpp"
#include "engine/pipeline/points_on_planes.hpp"
#include "engine/pipeline/sequencing.hpp"
#include "io/job_file.hpp"
#include "solvers/collision/cell.hpp"
#include "solvers/collision/cell_model.hpp"
#include "solvers/robot/pose_ik.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

struct JobPlan {
  std::string job_file;                 // for messages
  std::string name;
  RobotModel model;
  std::vector<Vec3> points;             // projected onto the planes they lie on (points_on_planes.hpp)
  double plane_tolerance = 0;           // task.plane_tolerance, m
  std::vector<PlaneOffset> moved_onto_planes;  // the projections made, for `validate`
  IkSelection ik;                       // the allowed IK branches (task.ik)
  // Six-axis arms (dof() >= kPoseDof) only, else empty: the surface normal at each point (unit,
  // out of the surface; task.normals, task.normal or the plane the point lies on) and the
  // sampled tool rotations about the approach axis −n, in degrees (task.tool_rotation).
  std::vector<Vec3> normals;
  std::vector<double> tool_angles_deg;
  TourOptions tour;
  bool start_home = false;              // tour starts (and, closed, ends) at q = 0
  CellModel cell;                       // the planes and, in a robot cell, its collision model
  TransferSettings transfer;
  int refine_grid = 0;                  // transfer.refine_grid: the tours' sharp grid, 0 = off
  int refine_knots = 0;                 // transfer.refine_knots: the refined paths' interior knots
  GaSettings ga;
  MatrixMode matrix_mode = MatrixMode::automatic;  // sequence.matrix as written (matrix_plan.hpp resolves it)
  int candidates = kDefaultCandidates;             // sequence.candidates (K)
  std::string out_dir;
  std::string cache_path;               // empty = no cache
  double trajectory_rate = 500;
  std::vector<ExportFormat> exports;    // output.export: written for the min_time tour into out_dir/export/
  std::optional<double> export_rate;    // output.export_rate; none: each format's default
  int threads = 0;                      // 0 = all cores
  std::string effective_config;         // the job with every default filled in (YAML), for `validate`
};

// Where a task's surface normals come from: a points CSV's nx,ny,nz (one per point, unit), else
// task.normal (unit, every point), else minus the normal of the first obstacle plane the point
// lies on (obstacle normals point into the material, away from the free side).
struct TaskNormals {
  std::vector<Vec3> per_point;  // one per point or empty
  std::optional<Vec3> common;
};

// The tool axes of a job's task on plan.points (already placed on their planes), the job file's
// and the library's plan_tour alike: a six-axis arm, or any arm with `standoff_m` > 0, takes the
// surface normal at every point (TaskNormals); each point then moves `standoff_m` out along its
// normal; a six-axis arm keeps the normals and the tool rotations `tool_angles_deg` (plan.normals,
// plan.tool_angles_deg). Returns the first point (0-based) without a surface normal, leaving the
// plan as it was, or nullopt.
std::optional<std::size_t> place_tool_axes(JobPlan& plan, const TaskNormals& normals,
                                           const std::vector<PlaneObstacle>& planes, double standoff_m,
                                           const std::vector<double>& tool_angles_deg);

// The robot a job describes: preset or URDF, then the job's bounds, friction and payload.
RobotModel build_robot(const JobConfig& job);

// The job's `output` section into a plan whose model is set: the folder, the cache, the
// trajectory and export rates, the export formats (urscript only for a six-joint arm, an
// InputError at output.export otherwise), and the effective configuration it echoes.
void set_job_outputs(const JobConfig& job, JobPlan& plan);

}  // namespace robotour
