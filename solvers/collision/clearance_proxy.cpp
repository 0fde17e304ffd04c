#include "solvers/collision/clearance_proxy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robotour {

ClearanceProxy::ClearanceProxy(const CollisionModel& model) : model_(model), field_(model) {
  const int links = model.link_count();
  for (int l = 0; l < links; ++l) {
    first_sphere_.push_back(static_cast<int>(spheres_.size()));
    // The capsule's segment runs the whole length of the shape; spheres of the capsule's radius
    // stop a radius short of its ends, so that they do not overhang a cylinder's end faces (the
    // drill's tip, where the arm comes closest to the part).
    const CollisionModel::BoundingCapsule& c = model.link_capsule(l);
    const double length = (c.b - c.a).norm();
    const double span = std::max(0.0, length - 2.0 * c.radius);
    const int count = 1 + static_cast<int>(std::ceil(span / (kSphereSpacing * c.radius)));
    const Vec3 axis = length > 0.0 ? Vec3((c.b - c.a) / length) : Vec3::Zero();
    const Vec3 first = 0.5 * (c.a + c.b) - 0.5 * span * axis;
    for (int i = 0; i < count; ++i) {
      const double at = count == 1 ? 0.5 * span : span * i / (count - 1);
      spheres_.push_back({l, first + at * axis, c.radius});
    }
    link_bound_.push_back({l, 0.5 * (c.a + c.b), 0.5 * span + c.radius});
  }
  first_sphere_.push_back(static_cast<int>(spheres_.size()));
  obstacle_required_.assign(static_cast<std::size_t>(links), -1.0);
  for (const CollisionPair& p : model.pairs()) {
    if (p.self) {
      self_pairs_.emplace_back(p.link, p.other);
    } else {
      double& r = obstacle_required_[static_cast<std::size_t>(p.link)];
      r = std::max(r, p.required);
    }
  }
  std::sort(self_pairs_.begin(), self_pairs_.end());
  self_pairs_.erase(std::unique(self_pairs_.begin(), self_pairs_.end()), self_pairs_.end());
}

Vec3 ClearanceProxy::world_centre(const CollisionData& data, const LinkSphere& s) const {
  const int body = model_.cell().links[static_cast<std::size_t>(s.link)].body;
  if (body == kBaseBody) return s.centre;
  return data.link_rotation(s.link) * s.centre + data.joint_origin(body);
}

void ClearanceProxy::add_point_gradient(const CollisionData& data, int link, const Vec3& x, const Vec3& n,
                                        double sign, JointVec& gradient) const {
  // d(n · x)/dq_k = n · (z_k × (x − o_k)) for the joints that move the link's body.
  const int body = model_.cell().links[static_cast<std::size_t>(link)].body;
  for (int k = 0; k <= body; ++k)
    gradient[k] += sign * n.dot(data.joint_axis(k).cross(x - data.joint_origin(k)));
}

double ClearanceProxy::margin(const CollisionData& data, JointVec* gradient) const {
  std::vector<Vec3> centre(spheres_.size()), link_centre(link_bound_.size());
  for (std::size_t s = 0; s < spheres_.size(); ++s) centre[s] = world_centre(data, spheres_[s]);
  for (std::size_t l = 0; l < link_bound_.size(); ++l) link_centre[l] = world_centre(data, link_bound_[l]);
  double best = std::numeric_limits<double>::infinity();
  int best_sphere = -1, best_other = -1;  // best_other < 0: against the obstacles
  Vec3 best_direction = Vec3::Zero();
  for (int l = 0; l < model_.link_count(); ++l) {
    const double required = obstacle_required_[static_cast<std::size_t>(l)];
    if (required < 0.0) continue;
    // The interpolated field changes by at most √3 per metre (each of its partial derivatives is
    // a difference of nodes over their spacing, at most 1 for a distance), so no sphere of the
    // link reads less than this: the link is passed over without changing the result.
    const LinkSphere& whole = link_bound_[static_cast<std::size_t>(l)];
    const double reach = whole.radius - spheres_[static_cast<std::size_t>(first_sphere_[l])].radius;
    const double spheres_radius = spheres_[static_cast<std::size_t>(first_sphere_[l])].radius;
    if (field_.distance(link_centre[l]) - std::sqrt(3.0) * reach - spheres_radius - required >= best) continue;
    for (int s = first_sphere_[l]; s < first_sphere_[l + 1]; ++s) {
      Vec3 g;
      const double m = field_.distance(centre[s], gradient ? &g : nullptr) - spheres_[s].radius - required;
      if (m < best) {
        best = m;
        best_sphere = s;
        best_other = -1;
        best_direction = g;
      }
    }
  }
  for (const auto& [a, b] : self_pairs_) {
    if ((link_centre[a] - link_centre[b]).norm() - link_bound_[a].radius - link_bound_[b].radius >= best) continue;
    for (int s = first_sphere_[a]; s < first_sphere_[a + 1]; ++s)
      for (int t = first_sphere_[b]; t < first_sphere_[b + 1]; ++t) {
        const Vec3 apart = centre[s] - centre[t];
        const double m = apart.norm() - spheres_[s].radius - spheres_[t].radius;
        if (m < best) {
          best = m;
          best_sphere = s;
          best_other = t;
          best_direction = apart.norm() > 0.0 ? Vec3(apart.normalized()) : Vec3::Zero();
        }
      }
  }
  if (gradient) {
    *gradient = JointVec::Zero(model_.model().dof());
    if (best_sphere >= 0) {
      const std::size_t s = static_cast<std::size_t>(best_sphere);
      add_point_gradient(data, spheres_[s].link, centre[s], best_direction, 1.0, *gradient);
      if (best_other >= 0) {
        const std::size_t t = static_cast<std::size_t>(best_other);
        add_point_gradient(data, spheres_[t].link, centre[t], best_direction, -1.0, *gradient);
      }
    }
  }
  return best;
}

}  // namespace robotour
