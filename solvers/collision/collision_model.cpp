#include "solvers/collision/collision_model.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {
// FCL's GJK stops when the distance changes by less than this (m): far below any clearance, and
// the certification subtracts it from every distance it relies on (continuous_check.cpp).
constexpr double kGjkTolerance = 1e-7;
// FCL's own GJK (GST_INDEP) rather than libccd's: libccd's distance between two boxes is off by
// up to 5 % at some offsets (an over-estimate, which a certificate cannot accept), while the
// independent solver is exact on the same cases (tests/test_collision.cpp checks closed forms).
constexpr fcl::GJKSolverType kSolver = fcl::GST_INDEP;

// The shape's farthest point from its local origin.
double bounding_radius(const Shape& s) {
  if (const auto* b = std::get_if<Box>(&s)) return 0.5 * b->size.norm();
  if (const auto* c = std::get_if<Cylinder>(&s)) return std::hypot(c->radius, 0.5 * c->length);
  if (const auto* p = std::get_if<Sphere>(&s)) return p->radius;
  double r = 0.0;
  for (const Vec3& v : std::get<std::shared_ptr<const TriangleMesh>>(s)->vertices) r = std::max(r, v.norm());
  return r;
}

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const Shape& s, const std::string& what) {
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(what + ": " + name + " must be positive");
  };
  if (const auto* b = std::get_if<Box>(&s)) {
    for (int i = 0; i < 3; ++i) positive(b->size[i], "box size");
    return std::make_shared<fcl::Boxd>(b->size.x(), b->size.y(), b->size.z());
  }
  if (const auto* c = std::get_if<Cylinder>(&s)) {
    positive(c->radius, "cylinder radius");
    positive(c->length, "cylinder length");
    return std::make_shared<fcl::Cylinderd>(c->radius, c->length);
  }
  if (const auto* p = std::get_if<Sphere>(&s)) {
    positive(p->radius, "sphere radius");
    return std::make_shared<fcl::Sphered>(p->radius);
  }
  const auto& mesh = std::get<std::shared_ptr<const TriangleMesh>>(s);
  if (!mesh || mesh->triangles.empty()) throw std::invalid_argument(what + ": the mesh has no triangles");
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh->vertices.begin(), mesh->vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh->triangles.size());
  for (const auto& t : mesh->triangles) {
    for (int i : t)
      if (i < 0 || i >= static_cast<int>(vertices.size())) throw std::invalid_argument(what + ": triangle index out of range");
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  }
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

fcl::Transform3d to_fcl(const Pose& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = p.rotation;
  t.translation() = p.translation;
  return t;
}

// Bodies whose shapes touch by construction: one body, or a joint between them.
bool adjacent(int body_a, int body_b) { return std::abs(body_a - body_b) <= 1; }
}  // namespace

bool AllowedPairs::allows(int a, int b) const {
  const std::pair<int, int> key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  return std::binary_search(pairs.begin(), pairs.end(), key);
}

struct CollisionModel::Geometry {
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> links, obstacles;
  std::vector<fcl::Transform3d> link_pose;  // link → its body's joint frame (world for the base)
  std::vector<fcl::Transform3d> obstacle_pose;
};

CollisionModel::CollisionModel(const RobotModel& model, const Cell& cell, const AllowedPairs& allowed)
    : model_(model), cell_(cell), geometry_(std::make_unique<Geometry>()) {
  build();
  const int n = link_count();
  // A base link never moves, so its distance to an obstacle is the same on every path: it is a
  // property of the cell, not of a transfer, and is left out of the pairs.
  for (int l = 0; l < n; ++l) {
    if (cell_.links[l].body == kBaseBody) continue;
    for (int o = 0; o < static_cast<int>(cell_.obstacles.size()); ++o) pairs_.push_back({l, o, false, cell_.settings.clearance});
  }
  if (cell_.settings.self)
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (adjacent(cell_.links[a].body, cell_.links[b].body) || allowed.allows(a, b)) continue;
        pairs_.push_back({a, b, true, 0.0});
      }
}

CollisionModel::CollisionModel(const RobotModel& model, const Cell& cell, std::vector<CollisionPair> pairs)
    : model_(model), cell_(cell), pairs_(std::move(pairs)), geometry_(std::make_unique<Geometry>()) {
  build();
  const int n = link_count(), solids = static_cast<int>(cell_.obstacles.size());
  for (const CollisionPair& p : pairs_)
    if (p.link < 0 || p.link >= n || p.other < 0 || p.other >= (p.self ? n : solids))
      throw std::invalid_argument("a collision pair names no link or obstacle of the cell");
}

void CollisionModel::build() {
  const int dof = model_.dof();
  for (const LinkShape& l : cell_.links) {
    if (l.body < kBaseBody || l.body >= dof)
      throw std::invalid_argument("link " + l.link + " rides on body " + std::to_string(l.body) + " of a " +
                                  std::to_string(dof) + "-joint model");
    geometry_->links.push_back(make_geometry(l.shape, "link " + l.link));
    geometry_->link_pose.push_back(to_fcl(l.pose));
  }
  for (const CellObstacle& o : cell_.obstacles) {
    geometry_->obstacles.push_back(make_geometry(o.shape, o.name));
    geometry_->obstacle_pose.push_back(to_fcl(o.pose));
  }
  const int n = link_count();
  // reach_[l][k]: |p − o_k| ≤ Σ_{m=k+1..body} |origin_m| + (link l's radius about its body's origin).
  reach_.assign(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(dof), 0.0));
  for (int l = 0; l < n; ++l) {
    const LinkShape& s = cell_.links[l];
    const double radius = s.pose.translation.norm() + bounding_radius(s.shape);
    for (int k = 0; k <= s.body; ++k) {
      double r = radius;
      for (int m = k + 1; m <= s.body; ++m) r += model_.joints[m].origin.norm();
      reach_[l][k] = r;
    }
  }
}

CollisionModel::~CollisionModel() = default;

std::string CollisionModel::describe(const CollisionPair& p) const {
  const std::string& a = cell_.links[p.link].link;
  if (p.self) return "links " + a + " and " + cell_.links[p.other].link;
  return "link " + a + " and " + cell_.obstacles[p.other].name;
}

struct CollisionData::Objects {
  std::vector<fcl::CollisionObjectd> links, obstacles;
};

CollisionData::CollisionData(const CollisionModel& model)
    : model_(model), objects_(std::make_unique<Objects>()) {
  const CollisionModel::Geometry& g = model_.geometry();
  for (std::size_t l = 0; l < g.links.size(); ++l) objects_->links.emplace_back(g.links[l], g.link_pose[l]);
  for (std::size_t o = 0; o < g.obstacles.size(); ++o) objects_->obstacles.emplace_back(g.obstacles[o], g.obstacle_pose[o]);
  for (auto& o : objects_->obstacles) o.computeAABB();
  origin_.assign(static_cast<std::size_t>(model_.model().dof()), Vec3::Zero());
  axis_.assign(origin_.size(), Vec3::UnitZ());
}

CollisionData::~CollisionData() = default;

namespace {
// Adds the lifetime of this object to a running total of seconds.
class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

void CollisionData::set_configuration(const JointVec& q) {
  const Stopwatch watch(seconds_);
  const RobotModel& m = model_.model();
  RobotData data;
  forward_kinematics(m, data, q);
  for (int k = 0; k < m.dof(); ++k) {
    origin_[k] = data.world_origin[k];
    axis_[k] = data.world_rotation[k] * m.joints[k].axis;
  }
  const CollisionModel::Geometry& g = model_.geometry();
  for (std::size_t l = 0; l < objects_->links.size(); ++l) {
    const int body = model_.cell().links[l].body;
    if (body == kBaseBody) continue;  // placed in the world once, at construction
    fcl::Transform3d frame = fcl::Transform3d::Identity();
    frame.linear() = data.world_rotation[body];
    frame.translation() = data.world_origin[body];
    objects_->links[l].setTransform(frame * g.link_pose[l]);
  }
}

PairDistance CollisionData::distance(const CollisionPair& p, bool signed_depth) const {
  const Stopwatch watch(seconds_);
  ++queries_;
  const fcl::CollisionObjectd& a = objects_->links[p.link];
  const fcl::CollisionObjectd& b = p.self ? objects_->links[p.other] : objects_->obstacles[p.other];
  fcl::DistanceRequestd request(true, signed_depth, 0.0, 0.0, kGjkTolerance, kSolver);
  fcl::DistanceResultd result;
  // FCL answers a primitive–mesh query by swapping the two objects without swapping the witness
  // points back, so the mesh goes first and the points are swapped here.
  const bool swap = a.getObjectType() == fcl::OT_GEOM && b.getObjectType() == fcl::OT_BVH;
  if (swap) fcl::distance(&b, &a, request, result);
  else fcl::distance(&a, &b, request, result);
  PairDistance d;
  d.distance = result.min_distance;
  d.on_link = result.nearest_points[swap ? 1 : 0];
  d.on_other = result.nearest_points[swap ? 0 : 1];
  return d;
}

JointVec CollisionData::distance_gradient(const CollisionPair& p, const PairDistance& d) const {
  const RobotModel& m = model_.model();
  JointVec w = JointVec::Zero(m.dof());
  Vec3 n = d.on_link - d.on_other;
  const double length = n.norm();
  if (!(length > 1e-12)) return w;  // witnesses coincide (deep contact): no direction to move in
  n /= length;
  if (d.distance < 0.0) n = -n;  // in penetration the link's witness lies inside the other
  // d distance / d q_k = n · (z_k × (x − o_k)) for the joints that move each witness point.
  const int body_a = model_.cell().links[p.link].body;
  for (int k = 0; k <= body_a; ++k) w[k] += n.dot(axis_[k].cross(d.on_link - origin_[k]));
  if (p.self) {
    const int body_b = model_.cell().links[p.other].body;
    for (int k = 0; k <= body_b; ++k) w[k] -= n.dot(axis_[k].cross(d.on_other - origin_[k]));
  }
  return w;
}

AllowedPairs allowed_collision_pairs(const RobotModel& model, const Cell& cell, int samples, unsigned seed) {
  const int n = static_cast<int>(cell.links.size());
  auto index_of = [&](const std::string& name) {
    for (int i = 0; i < n; ++i)
      if (cell.links[i].link == name) return i;
    throw std::invalid_argument("collision.allow names link '" + name + "', which has no collision geometry");
  };
  AllowedPairs out;
  for (const auto& [a, b] : cell.settings.allow) {
    // A link may carry several shapes: allow every pair of them.
    const int ia = index_of(a), ib = index_of(b);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j && cell.links[i].link == cell.links[ia].link && cell.links[j].link == cell.links[ib].link)
          out.pairs.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(out.pairs.begin(), out.pairs.end());
  out.pairs.erase(std::unique(out.pairs.begin(), out.pairs.end()), out.pairs.end());
  if (!cell.settings.self || samples <= 0) return out;
  Cell links_only = cell;
  links_only.obstacles.clear();
  const CollisionModel probe(model, links_only, out);
  CollisionData data(probe);
  std::vector<int> contacts(probe.pairs().size(), 0);
  std::mt19937_64 rng(seed);
  JointVec q(model.dof());
  for (int s = 0; s < samples; ++s) {
    for (int j = 0; j < model.dof(); ++j) {
      // A continuous joint's ±1e9 "limits" would sample nothing useful: one turn covers it.
      const double lo = std::max(model.lower[j], -M_PI), hi = std::min(model.upper[j], M_PI);
      q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    data.set_configuration(q);
    for (std::size_t p = 0; p < probe.pairs().size(); ++p)
      if (data.distance(probe.pairs()[p], false).distance <= 0.0) ++contacts[p];
  }
  for (std::size_t p = 0; p < probe.pairs().size(); ++p)
    if (contacts[p] == 0 || contacts[p] == samples) out.pairs.emplace_back(probe.pairs()[p].link, probe.pairs()[p].other);
  std::sort(out.pairs.begin(), out.pairs.end());
  return out;
}

}  // namespace robotour
