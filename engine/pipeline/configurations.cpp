#include "engine/pipeline/configurations.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <set>

#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/tool_orientation.hpp"
#include "io/input_error.hpp"
#include "solvers/collision/continuous_check.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/pose_ik.hpp"

namespace robotour {

namespace {

std::string point_name(const JobPlan& plan, std::size_t i) {
  const Vec3& p = plan.points[i];
  return fmt::format("point P{} ({:.4f}, {:.4f}, {:.4f})", i + 1, p.x(), p.y(), p.z());
}

// One IK solution of a point, before the filters: its branch (what task.ik selects) and its name
// as a configuration (the branch, with the rotation tag for a pose).
struct Candidate {
  std::string branch, name;
  JointVec q;
};

std::vector<Candidate> position_candidates(const JobPlan& plan, std::size_t i) {
  std::vector<Candidate> out;
  for (IkSolution& s : solve_ik(plan.model, plan.points[i])) out.push_back({s.branch, s.branch, std::move(s.q)});
  if (out.empty())
    throw InputError(plan.job_file, fmt::format("task.points[{}]", i),
                     point_name(plan, i) + " is unreachable: " + ik_failure_reason(plan.model, plan.points[i]));
  return out;
}

std::vector<Candidate> pose_candidates(const JobPlan& plan, std::size_t i) {
  std::vector<Candidate> out;
  const Vec3& n = plan.normals[i];
  for (double angle : plan.tool_angles_deg) {
    const PoseTarget target{plan.points[i], tool_flange_rotation(n, angle)};
    for (IkSolution& s : solve_pose_ik(plan.model, target))
      out.push_back({s.branch, s.branch + rotation_tag(angle), std::move(s.q)});
  }
  if (out.empty()) {
    const double first = plan.tool_angles_deg.front();
    throw InputError(plan.job_file, fmt::format("task.points[{}]", i),
                     fmt::format("{} is unreachable with the tool along -n = ({:.4f}, {:.4f}, {:.4f}) at every sampled "
                                 "rotation ({} of them, task.tool_rotation); at {}°: {}",
                                 point_name(plan, i), -n.x(), -n.y(), -n.z(), plan.tool_angles_deg.size(), first,
                                 pose_ik_failure_reason(plan.model, {plan.points[i], tool_flange_rotation(n, first)})));
  }
  return out;
}

}  // namespace

std::vector<Configuration> compute_configurations(const JobPlan& plan, int* dropped_for_collision) {
  const bool pose = plan.model.dof() >= kPoseDof;
  std::vector<Configuration> configs;
  std::unique_ptr<ContinuousCheck> collision;
  if (plan.cell.checks_collision()) collision = std::make_unique<ContinuousCheck>(*plan.cell.collision);
  int dropped = 0;
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const std::vector<Candidate> all = pose ? pose_candidates(plan, i) : position_candidates(plan, i);
    std::vector<const Candidate*> allowed;
    for (const Candidate& c : all)
      if (plan.ik.allows(c.branch)) allowed.push_back(&c);
    if (allowed.empty()) {
      std::set<std::string> found;  // the branches, without the rotations
      for (const Candidate& c : all) found.insert(c.branch);
      std::string list;
      for (const std::string& b : found) list += (list.empty() ? "" : ", ") + b;
      throw InputError(plan.job_file, fmt::format("task.points[{}]", i),
                       point_name(plan, i) + " has no solution on the requested IK branches (task.ik); it is "
                                             "reachable with: " + list);
    }
    std::string overload, collides;
    std::size_t kept = 0;
    for (const Candidate* c : allowed) {
      const JointVec g = gravity_torques(plan.model, c->q);
      int worst = 0;
      for (int j = 1; j < plan.model.dof(); ++j)
        if (std::abs(g[j]) / plan.model.torque_limits[j] > std::abs(g[worst]) / plan.model.torque_limits[worst]) worst = j;
      if (std::abs(g[worst]) > plan.model.torque_limits[worst]) {
        overload += fmt::format("{}{}: joint {} needs {:.2f} N·m at rest, bound {:.2f} N·m", overload.empty() ? "" : "; ",
                                c->name, worst + 1, std::abs(g[worst]), plan.model.torque_limits[worst]);
        continue;
      }
      int pair = -1;
      if (collision) {
        const double margin = collision->margin_at(c->q, &pair);
        if (margin <= 0.0) {
          const CollisionPair& p = plan.cell.collision->pairs()[static_cast<std::size_t>(pair)];
          if (collides.empty())
            collides = fmt::format("{}: {} are {:.4f} m apart, {:.4f} m required", c->name,
                                   plan.cell.collision->describe(p), margin + p.required, p.required);
          ++dropped;
          continue;
        }
      }
      configs.push_back({static_cast<int>(i), c->name, c->q});
      ++kept;
    }
    if (kept == 0 && !collides.empty())
      throw InfeasibleError(point_name(plan, i) + ": every configuration collides at its task pose (the first, " + collides +
                            (overload.empty() ? ")" : "; others: gravity alone exceeds a torque bound)"));
    if (kept == 0) throw InfeasibleError(point_name(plan, i) + ": gravity alone exceeds a torque bound (" + overload + ")");
  }
  if (dropped_for_collision) *dropped_for_collision = dropped;
  return configs;
}

}  // namespace robotour
