// The public Obstacles: planes, a job's whole robot cell, or a robot cell from values.
#include <fmt/format.h>

#include <filesystem>
#include <type_traits>

#include "api/api_internal.hpp"
#include "api/pipeline.hpp"
#include "api/plan_settings.hpp"
#include "io/cell_from_job.hpp"
#include "io/input_error.hpp"
#include "io/job_file.hpp"

namespace robotour::api {

Obstacles::Obstacles() : impl_(std::make_shared<Impl>()) {}

namespace {

void check_finite(const Eigen::Vector3d& v, const std::string& argument) {
  for (int a = 0; a < 3; ++a)
    check_argument(finite_problem(v[a], argument_text(v[a])), fmt::format("{}[{}]", argument, a));
}

// The planes as the cell keeps them, each value by the job file's rule for its obstacles: entry
// (io/job_file.cpp, parse_plane), the entry and field named as there.
std::vector<PlaneObstacle> plane_obstacles(const std::vector<Plane>& planes, const std::string& argument) {
  std::vector<PlaneObstacle> out;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const Plane& p = planes[k];
    const std::string where = fmt::format("{}[{}]", argument, k);
    check_finite(p.point, where + ".point");
    check_finite(p.normal, where + ".normal");
    check_argument(plane_normal_problem(p.normal), where + ".normal");
    check_argument(finite_problem(p.clearance, argument_text(p.clearance)), where + ".clearance");
    check_argument(nonnegative_problem(p.clearance, argument_text(p.clearance)), where + ".clearance");
    out.push_back({p.point, unit_plane_normal(p.normal), p.clearance});
  }
  return out;
}

// One solid as the job file's parse_solid makes it, its values checked by the same rules.
CellObstacle solid_obstacle(const Solid& solid, const std::string& entry) {
  CellObstacle o;
  const auto positive = [&](double v, const char* field) {
    check_argument(positive_problem(v, argument_text(v)), entry + "." + field);
    return v;
  };
  std::string kind, mesh_file;
  const auto pose = [&](const auto& s) {
    check_finite(s.xyz, entry + ".xyz");
    check_finite(s.rpy, entry + ".rpy");
    o.pose = Pose{rotation_from_rpy(s.rpy), s.xyz};
  };
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Box>) {
          kind = "box";
          for (int a = 0; a < 3; ++a)
            check_argument(edge_length_problem(s.size[a], argument_text(s.size[a])), fmt::format("{}.size[{}]", entry, a));
          o.shape = robotour::Box{s.size};
        } else if constexpr (std::is_same_v<T, Cylinder>) {
          kind = "cylinder";
          const double radius = positive(s.radius, "radius");
          o.shape = robotour::Cylinder{radius, positive(s.length, "length")};
        } else if constexpr (std::is_same_v<T, Sphere>) {
          kind = "sphere";
          o.shape = robotour::Sphere{positive(s.radius, "radius")};
        } else {
          kind = "mesh";
          if (s.file.empty()) throw InputError("argument", entry + ".file", "expected the STL file's path, found nothing");
          mesh_file = std::filesystem::absolute(s.file).lexically_normal().string();
          check_argument(stl_file_problem(mesh_file), entry + ".file");
          positive(s.scale, "scale");
          o.shape = read_solid_mesh(mesh_file, s.scale, "argument", entry);
        }
        pose(s);
      },
      solid);
  o.name = solid_name(entry, kind, mesh_file);
  return o;
}

// The collision: section's values, each by the job file's rule.
robotour::CollisionSettings collision_settings(const CollisionSettings& c) {
  robotour::CollisionSettings out;  // the job file's defaults
  out.enabled = true;
  if (c.self) out.self = *c.self;
  if (c.clearance_m) {
    check_argument(clearance_problem(*c.clearance_m, argument_text(*c.clearance_m)), "collision.clearance_m");
    out.clearance = *c.clearance_m;
  }
  if (c.detour_samples) {
    check_argument(detour_samples_problem(*c.detour_samples, argument_text(static_cast<long long>(*c.detour_samples))),
                   "collision.detour_samples");
    out.detour_samples = *c.detour_samples;
  }
  for (std::size_t k = 0; k < c.allow.size(); ++k) {
    const auto& [first, second] = c.allow[k];
    const std::string key = fmt::format("collision.allow[{}]", k);
    if (first.empty() || second.empty())
      throw InputError("argument", key, "expected a pair [link_a, link_b] of link names, found an empty name");
    check_argument(allow_pair_problem(first, second, out.allow), key);
    out.allow.emplace_back(first, second);
  }
  return out;
}

}  // namespace

Obstacles::Obstacles(const std::vector<Plane>& planes) {
  impl_ = reporting_errors([&] {
    auto impl = std::make_shared<Impl>();
    impl->cell.planes = plane_obstacles(planes, "obstacles");
    return std::shared_ptr<const Impl>(std::move(impl));
  });
}

Obstacles Obstacles::cell(const Robot& robot, const std::vector<Plane>& planes, const std::vector<Solid>& solids,
                          const std::optional<CollisionSettings>& collision) {
  Obstacles out;
  out.impl_ = reporting_errors([&] {
    std::vector<PlaneObstacle> plane_list = plane_obstacles(planes, "planes");
    std::vector<CellObstacle> solid_list;
    for (std::size_t k = 0; k < solids.size(); ++k) solid_list.push_back(solid_obstacle(solids[k], fmt::format("solids[{}]", k)));
    // As a job file: solid obstacles turn collision checking on, with the section's defaults.
    robotour::CollisionSettings settings;
    if (collision) settings = collision_settings(*collision);
    settings.enabled = collision.has_value() || !solid_list.empty();
    const RobotModel& model = robot.impl().model;
    const Cell cell = make_cell(std::move(plane_list), std::move(solid_list), settings, robot.impl().cell, model, "argument");
    auto impl = std::make_shared<Impl>();
    impl->cell = cell_model_of(cell, model, "argument");
    return std::shared_ptr<const Impl>(std::move(impl));
  });
  return out;
}

Obstacles Obstacles::from_job(const std::string& job_path) {
  Obstacles out;
  out.impl_ = reporting_errors([&] {
    auto impl = std::make_shared<Impl>();
    impl->cell = load_job_plan(job_path).cell;  // the whole job checked, as `robotour validate` checks it
    return std::shared_ptr<const Impl>(std::move(impl));
  });
  return out;
}

const CellModel& cell_for(const RobotModel& model, const Obstacles& obstacles) {
  const CellModel& cell = obstacles.impl().cell;
  if (cell.checks_collision() && cell.collision->model().fingerprint() != model.fingerprint())
    throw InputError("argument", "obstacles",
                     fmt::format("the job's robot cell was built for robot '{}' as that job describes it; give the "
                                 "robot of the same job (Robot::from_job), not '{}'",
                                 cell.collision->model().name, model.name));
  return cell;
}

std::vector<Plane> Obstacles::planes() const {
  std::vector<Plane> out;
  for (const PlaneObstacle& p : impl_->cell.planes) out.push_back({p.point, p.normal, p.clearance});
  return out;
}

bool Obstacles::checks_collision() const { return impl_->cell.checks_collision(); }

}  // namespace robotour::api
