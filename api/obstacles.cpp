// The public Obstacles: planes, or a job's whole robot cell.
#include <fmt/format.h>

#include <cmath>

#include "api/api_internal.hpp"
#include "api/plan_settings.hpp"
#include "engine/job_plan.hpp"
#include "io/input_error.hpp"

namespace robotour::api {

Obstacles::Obstacles() : impl_(std::make_shared<Impl>()) {}

Obstacles::Obstacles(const std::vector<Plane>& planes) {
  impl_ = reporting_errors([&] {
    auto impl = std::make_shared<Impl>();
    for (std::size_t k = 0; k < planes.size(); ++k) {
      const Plane& p = planes[k];
      const std::string where = fmt::format("obstacles[{}]", k);
      if (!p.point.allFinite() || !p.normal.allFinite())
        throw InputError("argument", where, "expected a finite point and a finite normal");
      check_argument(plane_normal_problem(p.normal), where + ".normal");  // as a job file's plane
      if (!(p.clearance >= 0.0) || !std::isfinite(p.clearance))
        throw InputError("argument", where, "expected a finite clearance >= 0 (metres)");
      impl->cell.planes.push_back({p.point, unit_plane_normal(p.normal), p.clearance});
    }
    return std::shared_ptr<const Impl>(std::move(impl));
  });
}

Obstacles Obstacles::from_job(const std::string& job_path) {
  Obstacles out;
  out.impl_ = reporting_errors([&] {
    auto impl = std::make_shared<Impl>();
    impl->cell = load_job_plan(job_path, {}).cell;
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
