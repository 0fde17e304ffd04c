#pragma once
// What the public types of include/robotour/robotour.hpp hold: the engine's own values. Only
// api/*.cpp sees this header, so the installed header needs Eigen alone.
#include <memory>
#include <optional>

#include "api/reporting_errors.hpp"
#include "engine/output/run_record.hpp"
#include "engine/pipeline/job_plan.hpp"
#include "io/cell_from_job.hpp"
#include "io/transfer_cache.hpp"
#include "robotour/robotour.hpp"
#include "solvers/collision/cell_model.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/trajectory_sampler.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour::api {

struct Robot::Impl {
  RobotModel model;
  CellRobot cell;  // its URDF chain and tool: the link shapes of a robot cell (Obstacles::cell)
};

struct Obstacles::Impl {
  CellModel cell;
};

struct Transfer::Context {
  RobotModel model;
  robotour::TransferSettings settings;
  TransferResult result;
};

struct Plan::Impl {
  RunRecord run;  // the planner's record: configurations, matrix, tours, refined transfers
};

struct Cache::Impl {
  std::optional<TransferCache> cache;
};

// The engine's settings: the command line's defaults with what `s` sets, each within the bounds of
// its field table entry (a job file's transfer: keys), else an InputError naming it.
robotour::TransferSettings engine_settings(const TransferSettings& s);

// The cell as the solvers take it, for `model`: an InputError (exit 2) when a job's collision model
// was built for another robot (its link shapes ride on that robot's joints).
const CellModel& cell_for(const RobotModel& model, const Obstacles& obstacles);

// An InputError (exit 2) naming the argument, when `q` does not have one angle per joint.
void check_configuration(const RobotModel& model, const Eigen::VectorXd& q, const char* argument);

// An InputError (exit 2) for a sample rate that is not positive and finite.
void check_rate(double rate_hz);

// The public record of a transfer the engine solved (sampleable: it keeps the model and settings).
Transfer transfer_of(const RobotModel& model, const robotour::TransferSettings& settings, const Eigen::VectorXd& qa,
                     const Eigen::VectorXd& qb, const TransferResult& result);

// Samples as the public Trajectory, one row each.
Trajectory trajectory_of(const std::vector<TrajectorySample>& samples, int dof);

// The public plan of a planner's record; `seconds`: the call's wall time.
Plan plan_of(RunRecord run, double seconds);

// A job's robot (Robot::from_job) from its parsed file: the model with the job's bounds, friction,
// payload and tool, and the URDF chain and tool a robot cell takes the arm's shapes from.
Robot robot_of_job(const JobConfig& job);

// Where a tour plan's values come from: plan_tour's arguments (each error names one), or a job
// file (run_job, api/pipeline.cpp), whose reader has checked every single value by the same rules
// (io/job_file.hpp, "One rule per value"). What only the whole plan shows (a point beyond an
// obstacle plane, a point without a surface normal, an arm tours cannot be planned for) is then
// said in the job file's words at its keys, and the points CSV's normals are taken as the unit
// vectors its reader made them.
struct PlanSource {
  std::string job_file;  // empty: plan_tour's arguments
  bool job() const { return !job_file.empty(); }
};

// The engine's plan of a tour over task points, the one way from values to what TourPlanner runs
// (engine/pipeline/tour_planner.hpp) for plan_tour and run_job alike: every value checked, the points put
// onto the planes they lie on and moved out by the standoff, the tool axes, the IK branches, the
// tour's, the solvers' and the GA's settings. The output settings are the caller's.
JobPlan points_plan(const Robot& robot, const std::vector<Eigen::Vector3d>& points, const Obstacles& obstacles,
                    const PlanSettings& settings, const PlanSource& source = {});

}  // namespace robotour::api
