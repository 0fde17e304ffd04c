#include "solvers/collision/collision_model.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

#include "solvers/collision/clearance_proxy.hpp"
#include "solvers/collision/fcl_geometry.hpp"
#include "solvers/collision/segment_distance.hpp"
#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {
// Contacts a penetration query collects; the deepest gives the depth and the direction out.
constexpr std::size_t kMaxContacts = 8;

// The centre of a shape's bounding sphere in its own frame: the origin of a primitive (they are
// centred), the middle of a mesh's bounding box.
Vec3 bounding_centre(const Shape& s) {
  const auto* mesh = std::get_if<std::shared_ptr<const TriangleMesh>>(&s);
  if (!mesh || (*mesh)->vertices.empty()) return Vec3::Zero();
  Vec3 lo = (*mesh)->vertices.front(), hi = lo;
  for (const Vec3& v : (*mesh)->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return 0.5 * (lo + hi);
}

// The shape's farthest point from `centre` (in its own frame).
double bounding_radius(const Shape& s, const Vec3& centre = Vec3::Zero()) {
  if (const auto* b = std::get_if<Box>(&s)) return centre.norm() + 0.5 * b->size.norm();
  if (const auto* c = std::get_if<Cylinder>(&s)) return centre.norm() + std::hypot(c->radius, 0.5 * c->length);
  if (const auto* p = std::get_if<Sphere>(&s)) return centre.norm() + p->radius;
  double r = 0.0;
  for (const Vec3& v : std::get<std::shared_ptr<const TriangleMesh>>(s)->vertices) r = std::max(r, (v - centre).norm());
  return r;
}

// A capsule around the shape, in its own frame: the segment runs through the middle of the shape's
// box along its longest side, and the radius is the farthest point's distance to it.
CollisionModel::BoundingCapsule bounding_capsule(const Shape& s) {
  Vec3 half = Vec3::Zero(), middle = Vec3::Zero();
  const auto* mesh = std::get_if<std::shared_ptr<const TriangleMesh>>(&s);
  if (const auto* b = std::get_if<Box>(&s)) half = 0.5 * b->size;
  if (const auto* c = std::get_if<Cylinder>(&s)) half = Vec3(c->radius, c->radius, 0.5 * c->length);
  if (const auto* p = std::get_if<Sphere>(&s)) return {Vec3::Zero(), Vec3::Zero(), p->radius};
  if (mesh && !(*mesh)->vertices.empty()) {
    Vec3 lo = (*mesh)->vertices.front(), hi = lo;
    for (const Vec3& v : (*mesh)->vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    middle = 0.5 * (lo + hi);
    half = 0.5 * (hi - lo);
  }
  int axis = 0;
  half.maxCoeff(&axis);
  CollisionModel::BoundingCapsule out;
  out.a = out.b = middle;
  out.a[axis] -= half[axis];
  out.b[axis] += half[axis];
  if (mesh) {
    // The vertices' hull holds every triangle, and the capsule is convex.
    for (const Vec3& v : (*mesh)->vertices) out.radius = std::max(out.radius, segment_distance(v, v, out.a, out.b));
  } else if (std::holds_alternative<Cylinder>(s)) {
    out.radius = half.x();
  } else {
    Vec3 across = half;
    across[axis] = 0.0;
    out.radius = across.norm();  // the box's far edges
  }
  return out;
}

CollisionModel::BoundingCapsule placed(const Pose& pose, const CollisionModel::BoundingCapsule& c) {
  return {pose.apply(c.a), pose.apply(c.b), c.radius};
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

// A mesh cut into parts of at most kMeshPartTriangles triangles by median splits of the triangle
// centroids along the longest side of their box (deterministic: the same cell gives the same
// parts on every process); a primitive is its own single part.
void split_triangles(const TriangleMesh& mesh, std::vector<int>& triangles, std::vector<std::vector<int>>& out) {
  if (static_cast<int>(triangles.size()) <= CollisionModel::kMeshPartTriangles) {
    out.push_back(triangles);
    return;
  }
  auto centroid = [&](int t) {
    const auto& v = mesh.triangles[static_cast<std::size_t>(t)];
    return Vec3((mesh.vertices[v[0]] + mesh.vertices[v[1]] + mesh.vertices[v[2]]) / 3.0);
  };
  Vec3 lo = centroid(triangles.front()), hi = lo;
  for (int t : triangles) {
    lo = lo.cwiseMin(centroid(t));
    hi = hi.cwiseMax(centroid(t));
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const auto middle = triangles.begin() + static_cast<std::ptrdiff_t>(triangles.size() / 2);
  std::nth_element(triangles.begin(), middle, triangles.end(), [&](int a, int b) {
    const double ca = centroid(a)[axis], cb = centroid(b)[axis];
    return ca < cb || (ca == cb && a < b);
  });
  std::vector<int> left(triangles.begin(), middle), right(middle, triangles.end());
  split_triangles(mesh, left, out);
  split_triangles(mesh, right, out);
}

std::vector<Shape> mesh_parts(const Shape& shape) {
  const auto* whole = std::get_if<std::shared_ptr<const TriangleMesh>>(&shape);
  if (!whole || !*whole || static_cast<int>((*whole)->triangles.size()) <= CollisionModel::kMeshPartTriangles) return {shape};
  const TriangleMesh& mesh = **whole;
  std::vector<int> all(mesh.triangles.size());
  for (std::size_t t = 0; t < all.size(); ++t) all[t] = static_cast<int>(t);
  std::vector<std::vector<int>> groups;
  split_triangles(mesh, all, groups);
  std::vector<Shape> parts;
  for (const std::vector<int>& group : groups) {
    auto part = std::make_shared<TriangleMesh>();
    part->source = mesh.source;
    std::vector<int> index(mesh.vertices.size(), -1);
    for (int t : group) {
      std::array<int, 3> tri{};
      for (int c = 0; c < 3; ++c) {
        const int v = mesh.triangles[static_cast<std::size_t>(t)][c];
        if (v < 0 || v >= static_cast<int>(mesh.vertices.size())) throw std::invalid_argument(mesh.source + ": triangle index out of range");
        if (index[v] < 0) {
          index[v] = static_cast<int>(part->vertices.size());
          part->vertices.push_back(mesh.vertices[v]);
        }
        tri[c] = index[v];
      }
      part->triangles.push_back(tri);
    }
    parts.emplace_back(std::shared_ptr<const TriangleMesh>(std::move(part)));
  }
  return parts;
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

CollisionModel::CollisionModel(const RobotModel& model, const Cell& cell, const AllowedPairs& allowed)
    : model_(model), cell_(cell), geometry_(std::make_unique<Geometry>()) {
  build();
  const int n = link_count();
  // A base link never moves, so its distance to an obstacle is the same on every path: it is a
  // property of the cell, not of a transfer, and is left out of the pairs.
  for (int l = 0; l < n; ++l) {
    if (cell_.links[l].body == kBaseBody) continue;
    for (int o = 0; o < part_count(); ++o) pairs_.push_back({l, o, false, cell_.settings.clearance});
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
  const int n = link_count(), solids = part_count();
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
    geometry_->link_support.push_back(support_shape(l.shape));
    const Vec3 centre = bounding_centre(l.shape);
    link_sphere_.push_back({l.pose.apply(centre), bounding_radius(l.shape, centre)});
    link_capsule_.push_back(placed(l.pose, bounding_capsule(l.shape)));
  }
  for (int k = 0; k < static_cast<int>(cell_.obstacles.size()); ++k) {
    const CellObstacle& o = cell_.obstacles[k];
    for (const Shape& part : mesh_parts(o.shape)) {
      geometry_->obstacles.push_back(make_geometry(part, o.name));
      geometry_->obstacle_pose.push_back(to_fcl(o.pose));
      const auto* mesh = std::get_if<std::shared_ptr<const TriangleMesh>>(&part);
      geometry_->part_triangles.push_back(mesh && *mesh ? bound_triangles(**mesh, o.pose) : std::vector<BoundTriangle>{});
      const Vec3 centre = bounding_centre(part);
      part_sphere_.push_back({o.pose.apply(centre), bounding_radius(part, centre)});
      part_capsule_.push_back(placed(o.pose, bounding_capsule(part)));
      part_obstacle_.push_back(k);
    }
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

const ClearanceProxy& CollisionModel::clearance_proxy() const {
  std::call_once(proxy_built_, [this] { proxy_ = std::make_unique<const ClearanceProxy>(*this); });
  return *proxy_;
}

std::string CollisionModel::describe(const CollisionPair& p) const {
  const std::string& a = cell_.links[p.link].link;
  if (p.self) return "links " + a + " and " + cell_.links[p.other].link;
  return "link " + a + " and " + cell_.obstacles[part_obstacle(p.other)].name;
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
  link_centre_.resize(g.links.size());
  link_rotation_.assign(g.links.size(), Mat3::Identity());
  link_axis_a_.resize(g.links.size());
  link_axis_b_.resize(g.links.size());
  for (std::size_t l = 0; l < g.links.size(); ++l) {
    link_centre_[l] = model_.link_sphere(static_cast<int>(l)).centre;
    link_axis_a_[l] = model_.link_capsule(static_cast<int>(l)).a;
    link_axis_b_[l] = model_.link_capsule(static_cast<int>(l)).b;
  }
}

CollisionData::~CollisionData() = default;

namespace {
// Adds the lifetime of this object to a running total of seconds, unless an enclosing Stopwatch
// on the same total is running (`depth` counts them): a closest-pair search and the queries it
// makes are counted once.
class Stopwatch {
 public:
  Stopwatch(double& total, int& depth) : total_(total), depth_(depth), start_(std::chrono::steady_clock::now()) { ++depth_; }
  ~Stopwatch() {
    if (--depth_ == 0) total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_;
  int& depth_;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

void CollisionData::set_configuration(const JointVec& q) {
  const Stopwatch watch(seconds_, timing_);
  const RobotModel& m = model_.model();
  q_ = q;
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
    const Pose frame_pose{data.world_rotation[body], data.world_origin[body]};
    link_centre_[l] = frame_pose.apply(model_.link_sphere(static_cast<int>(l)).centre);
    link_rotation_[l] = data.world_rotation[body];
    link_axis_a_[l] = frame_pose.apply(model_.link_capsule(static_cast<int>(l)).a);
    link_axis_b_[l] = frame_pose.apply(model_.link_capsule(static_cast<int>(l)).b);
  }
}

double CollisionData::distance_lower_bound(const CollisionPair& p) const {
  // Both the spheres and the capsules hold the shapes, so the greater of their bounds holds.
  const double ra = model_.link_sphere(p.link).radius, ca = model_.link_capsule(p.link).radius;
  const Vec3 &a0 = link_axis_a_[p.link], &a1 = link_axis_b_[p.link];
  if (p.self) {
    const double spheres = (link_centre_[p.link] - link_centre_[p.other]).norm() - ra - model_.link_sphere(p.other).radius;
    const double capsules = segment_distance(a0, a1, link_axis_a_[p.other], link_axis_b_[p.other]) - ca -
                            model_.link_capsule(p.other).radius;
    return std::max(spheres, capsules);
  }
  const CollisionModel::BoundingSphere& o = model_.part_sphere(p.other);
  const CollisionModel::BoundingCapsule& oc = model_.part_capsule(p.other);
  return std::max((link_centre_[p.link] - o.centre).norm() - ra - o.radius,
                  segment_distance(a0, a1, oc.a, oc.b) - ca - oc.radius);
}

double CollisionData::mesh_distance_lower_bound(const CollisionPair& p) const {
  if (p.self) return -std::numeric_limits<double>::infinity();
  const CollisionModel::Geometry& g = model_.geometry();
  const SupportShape& shape = g.link_support[static_cast<std::size_t>(p.link)];
  const std::vector<BoundTriangle>& triangles = g.part_triangles[static_cast<std::size_t>(p.other)];
  if (shape.kind == SupportShape::Kind::none || triangles.empty()) return -std::numeric_limits<double>::infinity();
  const Stopwatch watch(seconds_, timing_);
  // A primitive link's shape is centred on its bounding sphere's centre (bounding_centre).
  return triangle_lower_bound(shape, link_centre_[p.link],
                              link_rotation_[p.link] * model_.cell().links[static_cast<std::size_t>(p.link)].pose.rotation,
                              triangles);
}

PairDistance CollisionData::distance(const CollisionPair& p, bool signed_depth) const {
  const Stopwatch watch(seconds_, timing_);
  ++queries_;
  const fcl::CollisionObjectd& a = objects_->links[p.link];
  const fcl::CollisionObjectd& b = p.self ? objects_->links[p.other] : objects_->obstacles[p.other];
  // Never FCL's own signed distance: its penetration step asserts when its collision query finds
  // no contact. A penetration is measured below by a collision query of our own instead.
  const fcl::DistanceRequestd request(true, false, 0.0, 0.0, kGjkTolerance, kSolver);
  fcl::DistanceResultd result;
  // FCL answers a primitive–mesh query by swapping the two objects without swapping the witness
  // points back, so the mesh goes first and the points are swapped here.
  const bool swap = a.getObjectType() == fcl::OT_GEOM && b.getObjectType() == fcl::OT_BVH;
  const fcl::CollisionObjectd& first = swap ? b : a;
  const fcl::CollisionObjectd& second = swap ? a : b;
  fcl::distance(&first, &second, request, result);
  PairDistance d;
  d.distance = result.min_distance;
  d.on_link = result.nearest_points[swap ? 1 : 0];
  d.on_other = result.nearest_points[swap ? 0 : 1];
  if (d.distance > 0.0) {
    const Vec3 apart = d.on_link - d.on_other;
    if (apart.norm() > 0.0) d.direction = apart.normalized();
    return d;
  }
  d.distance = 0.0;  // in contact: FCL's value is implementation-defined
  if (!signed_depth) return d;
  fcl::CollisionRequestd contact_request(kMaxContacts, true);
  contact_request.gjk_solver_type = kSolver;
  fcl::CollisionResultd contacts;
  fcl::collide(&first, &second, contact_request, contacts);
  double deepest = -1.0;
  for (std::size_t k = 0; k < contacts.numContacts(); ++k) {
    const fcl::Contactd& c = contacts.getContact(k);
    // FCL's primitive pairs (cylinder against cylinder, for one) report some depths negated while
    // their normals point the right way (Collision.APenetrationReadsAsANegativeDistance): a
    // contact is a penetration of |depth|, never a positive distance.
    const double depth = std::abs(c.penetration_depth);
    if (!(depth > deepest)) continue;
    deepest = depth;
    d.distance = -depth;
    d.on_link = d.on_other = c.pos;
    // The contact normal points from the first object to the second: the link leaves the other
    // object along it when the link is second, against it when the link is first.
    const Vec3 n = c.normal;
    if (n.norm() > 0.0) d.direction = (swap ? n : Vec3(-n)).normalized();
  }
  return d;
}

double CollisionData::displacement_since(int l, const Vec3& centre, const Mat3& rotation) const {
  const std::size_t i = static_cast<std::size_t>(l);
  // A point x of the link, within r of its sphere's centre c in the body frame, moves by
  // (R₁ − R₀)(x − c) + (c₁ − c₀): at most |c₁ − c₀| + ‖R₁ − R₀‖₂·r. For two rotations ‖R₁ − R₀‖₂
  // is the Frobenius norm over √2 (its singular values are 2 sin(θ/2) twice and 0);
  // kRotationRounding covers products of rotations that are orthogonal only to rounding.
  constexpr double kRotationRounding = 1e-12;
  const double turn = (link_rotation_[i] - rotation).norm() / std::sqrt(2.0) + kRotationRounding;
  return (link_centre_[i] - centre).norm() + turn * model_.link_sphere(l).radius;
}

double CollisionData::link_displacement(int l, const DistanceMemory& memory) const {
  const std::size_t i = static_cast<std::size_t>(l);
  const double by_poses = displacement_since(l, memory.centre[i], memory.rotation[i]);
  // And along the straight joint-space line between the two configurations, no point moves more
  // than Σ_k reach(l, k)·|Δq_k| (the reach holds for every configuration): the smaller bound holds.
  double by_joints = 0.0;
  for (int k = 0; k <= model_.cell().links[i].body; ++k) by_joints += model_.reach(l, k) * std::abs(q_[k] - memory.q[k]);
  return std::min(by_poses, by_joints);
}

int CollisionData::closest_pair(bool signed_depth, PairDistance& out, double enough, DistanceMemory* memory) const {
  const Stopwatch watch(seconds_, timing_);
  const std::vector<CollisionPair>& pairs = model_.pairs();
  const bool remembered = memory && memory->signed_depth == signed_depth && memory->lower.size() == pairs.size();
  if (remembered) {
    // No distance has fallen by more than its links' points have moved since the memory's
    // configuration (the other side of an obstacle pair stands still), so each link's largest
    // displacement is what a remembered distance loses.
    link_motion_.resize(static_cast<std::size_t>(model_.link_count()));
    for (int l = 0; l < model_.link_count(); ++l)
      link_motion_[static_cast<std::size_t>(l)] = link_displacement(l, *memory);
  }
  if (memory) {
    memory->q = q_;
    memory->signed_depth = signed_depth;
    memory->lower.resize(pairs.size());
    memory->centre = link_centre_;
    memory->rotation = link_rotation_;
  }
  order_.clear();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const CollisionPair& cp = pairs[p];
    double bound = distance_lower_bound(cp);
    if (remembered) {
      const double moved = link_motion_[static_cast<std::size_t>(cp.link)] +
                           (cp.self ? link_motion_[static_cast<std::size_t>(cp.other)] : 0.0);
      bound = std::max(bound, memory->lower[p] - moved);
    }
    if (memory) memory->lower[p] = bound;
    order_.emplace_back(bound - cp.required, static_cast<int>(p));
  }
  // The pairs in the order of their bounds, taken from a heap: a search measures a handful of the
  // hundreds of pairs, so ordering only those it reaches is cheaper than sorting them all, and
  // the (bound, index) keys are distinct, so the order is the sorted one.
  const auto later = std::greater<std::pair<double, int>>();
  std::make_heap(order_.begin(), order_.end(), later);
  double best = std::numeric_limits<double>::infinity();
  int closest = -1;
  planes_tried_.assign(pairs.size(), false);
  for (auto unvisited = order_.end(); unvisited != order_.begin(); --unvisited) {
    const auto [bound, p] = order_.front();
    if (bound >= best || bound >= enough) break;  // no pair after this one can be closer, or close enough
    std::pop_heap(order_.begin(), unvisited, later);
    const CollisionPair& cp = pairs[static_cast<std::size_t>(p)];
    if (!planes_tried_[static_cast<std::size_t>(p)]) {
      // The triangles' planes before a query: a pair they lift above its bound goes back into
      // the heap at its new place, and is measured only if it comes up again.
      planes_tried_[static_cast<std::size_t>(p)] = true;
      const double planes = mesh_distance_lower_bound(cp) - cp.required;
      if (planes > bound) {
        if (memory) memory->lower[static_cast<std::size_t>(p)] = planes + cp.required;
        *(unvisited - 1) = {planes, p};
        std::push_heap(order_.begin(), unvisited, later);
        ++unvisited;  // the loop's step takes it back off: the heap keeps its size
        continue;
      }
    }
    const PairDistance d = distance(cp, signed_depth);
    // A measured distance is exact to GJK's tolerance; a contact's depth is FCL's estimate, so
    // a contact keeps the bound it had.
    if (memory && d.distance > 0.0) memory->lower[static_cast<std::size_t>(p)] = d.distance - kGjkTolerance;
    const double gap = d.distance - pairs[static_cast<std::size_t>(p)].required;
    if (gap < best) {
      best = gap;
      closest = p;
      out = d;
    }
  }
  return closest;
}

double CollisionData::approximate_margin(JointVec* gradient) const {
  const Stopwatch watch(seconds_, timing_);
  return model_.clearance_proxy().margin(*this, gradient);
}

JointVec CollisionData::distance_gradient(const CollisionPair& p, const PairDistance& d) const {
  const RobotModel& m = model_.model();
  JointVec w = JointVec::Zero(m.dof());
  // d distance / d q_k = n · (z_k × (x − o_k)) for the joints that move the link's witness
  // point, minus the same for the other link's in a self pair.
  const Vec3& n = d.direction;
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
    for (std::size_t p = 0; p < probe.pairs().size(); ++p) {
      const CollisionPair& pair = probe.pairs()[p];
      // Apart by their bounding spheres: not in contact, no query needed.
      if (data.distance_lower_bound(pair) > 0.0) continue;
      if (data.distance(pair, false).distance <= 0.0) ++contacts[p];
    }
  }
  for (std::size_t p = 0; p < probe.pairs().size(); ++p)
    if (contacts[p] == 0 || contacts[p] == samples) out.pairs.emplace_back(probe.pairs()[p].link, probe.pairs()[p].other);
  std::sort(out.pairs.begin(), out.pairs.end());
  return out;
}

}  // namespace robotour
