// The cell of a job (io/cell_from_job.hpp).
#include "io/cell_from_job.hpp"

#include <algorithm>
#include <memory>
#include <set>
#include <stdexcept>

#include "io/input_error.hpp"

namespace robotour {

UrdfChainSpec urdf_chain_spec(const RobotConfig& robot) {
  UrdfChainSpec spec;
  spec.file = robot.model;
  spec.base_link = robot.base_link;
  spec.tip_link = robot.tip_link;
  spec.joints = robot.joints;
  spec.locked = robot.locked;
  return spec;
}

LinkShape tool_link_shape(const RobotModel& model, const Vec3& tool_offset, double radius) {
  const double length = tool_offset.norm();
  const Vec3 flange = model.tip - tool_offset;
  LinkShape tool;
  tool.link = "tool";
  tool.body = model.dof() - 1;
  tool.shape = Cylinder{radius, length};
  // The cylinder's local z along the tool, its centre half way out.
  tool.pose.rotation = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), tool_offset / length).toRotationMatrix();
  tool.pose.translation = flange + 0.5 * tool_offset;
  return tool;
}

CellRobot cell_robot(const RobotConfig& robot) {
  CellRobot out;
  if (robot.is_urdf()) out.urdf = urdf_chain_spec(robot);
  out.tool_offset = robot.tool_offset;
  out.tool_radius_m = robot.tool_radius_m;
  out.source = robot.model;
  return out;
}

Cell make_cell(std::vector<PlaneObstacle> planes, std::vector<CellObstacle> solids, const CollisionSettings& settings,
               const CellRobot& robot, const RobotModel& model, const std::string& where) {
  Cell cell;
  cell.planes = std::move(planes);
  cell.settings = settings;
  if (!cell.settings.enabled) return cell;
  cell.obstacles = std::move(solids);
  if (robot.urdf) cell.links = load_urdf_link_shapes(*robot.urdf);
  if (robot.tool_radius_m > 0) cell.links.push_back(tool_link_shape(model, robot.tool_offset, robot.tool_radius_m));
  check_collision_geometry(cell, model, where, robot.source);
  return cell;
}

Cell cell_from_job(const JobConfig& job, const RobotModel& model) {
  std::vector<CellObstacle> solids;
  for (const JobSolid& solid : job.solids) solids.push_back(solid.obstacle);
  return make_cell(job.obstacles, std::move(solids), job.collision, cell_robot(job.robot), model, job.job_file);
}

void check_collision_geometry(const Cell& cell, const RobotModel& model, const std::string& job_file,
                              const std::string& robot_source) {
  if (!cell.settings.enabled) return;
  const auto is_arm = [](const LinkShape& s) { return s.link != "tool"; };
  const std::string why = cell.obstacles.empty() ? "collision checking (the collision section)"
                                                 : "the solid obstacles (they turn collision checking on)";
  if (std::none_of(cell.links.begin(), cell.links.end(), is_arm))
    throw InputError(job_file, "collision",
                     "robot '" + model.name + "' (" + robot_source + ") has no collision geometry, which " + why +
                         " needs: give its URDF links <collision> elements (box, cylinder, sphere or STL mesh; the "
                         "URDFs in jobs/robots/ have them), or remove the collision section and the solid obstacles");
  std::string bare;
  for (int body = 0; body < model.dof(); ++body)
    if (std::none_of(cell.links.begin(), cell.links.end(), [&](const LinkShape& s) { return s.body == body; }))
      bare += (bare.empty() ? "'" : ", '") + model.joints[body].name + "'";
  if (!bare.empty())
    throw InputError(job_file, "collision",
                     "robot '" + model.name + "' (" + robot_source + "): no link moved by joint(s) " + bare +
                         " (up to the next moving joint) has a <collision> element, so " + why +
                         " would miss that part of the arm: add collision geometry to those links");
  std::set<std::string> links;
  for (const LinkShape& s : cell.links) links.insert(s.link);
  for (std::size_t k = 0; k < cell.settings.allow.size(); ++k)
    for (const std::string& name : {cell.settings.allow[k].first, cell.settings.allow[k].second})
      if (!links.count(name)) {
        std::string known;
        for (const std::string& l : links) known += (known.empty() ? "" : ", ") + l;
        throw InputError(job_file, "collision.allow[" + std::to_string(k) + "]",
                         "link '" + name + "' has no collision geometry on robot '" + model.name +
                             "' (links with geometry: " + known + ")");
      }
}

CellModel cell_model_of(const Cell& cell, const RobotModel& model, const std::string& where) {
  CellModel out{cell.planes, nullptr};
  if (!cell.checks_collision()) return out;
  try {
    const AllowedPairs allowed = allowed_collision_pairs(model, cell, kAllowedPairSamples, kAllowedPairSeed);
    out.collision = std::make_shared<const CollisionModel>(model, cell, allowed);
  } catch (const std::invalid_argument& e) {
    throw InputError(where, "collision", e.what());
  }
  return out;
}

CellModel cell_model_from_job(const JobConfig& job, const RobotModel& model) {
  return cell_model_of(cell_from_job(job, model), model, job.job_file);
}

}  // namespace robotour
