#pragma once
// Whole-arm collision through FCL (docs/collision.md). CollisionModel is built once from the
// robot and its Cell and shared read-only by every thread: the FCL geometries, the list of pairs
// that must stay apart (each link against each solid obstacle with the cell's clearance, and the
// link pairs that self-collision checks), and the motion bounds the continuous check steps with.
// CollisionData is one thread's state: the FCL objects placed at a configuration (the split
// Pinocchio makes between GeometryModel and GeometryData). FCL stays inside the .cpp.
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "solvers/collision/cell.hpp"
#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Which links may touch (MoveIt's allowed-collision matrix): adjacent bodies, links on the same
// body, the pairs the cell lists, and the pairs that sampling found never in contact.
struct AllowedPairs {
  std::vector<std::pair<int, int>> pairs;  // link indices, first < second
  bool allows(int a, int b) const;
};

// One pair that must stay apart: a link and a part of a solid obstacle, or two links. A mesh
// obstacle is cut into parts of at most kMeshPartTriangles triangles, each with its own bounding
// sphere, so that the spheres' cheap bounds leave out the parts far from a link; a primitive
// obstacle is one part.
struct CollisionPair {
  int link = 0;
  int other = 0;        // obstacle part index (CollisionModel::part_obstacle), or the second link when self
  bool self = false;
  double required = 0;  // the least distance allowed, m (the clearance; 0 between links)
};

// The distance of one pair at one configuration, and where it is attained.
struct PairDistance {
  double distance = 0;  // signed, m (negative: penetration depth, when asked for)
  Vec3 on_link = Vec3::Zero(), on_other = Vec3::Zero();  // the witness points, world frame
  // Unit direction in which moving the link's witness point increases the distance (zero when
  // unknown: the shapes touch, or FCL found no contact to measure a penetration by).
  Vec3 direction = Vec3::Zero();
};

// What a closest-pair search learnt at one configuration: a lower bound on every pair's distance
// there, exact where it was measured. A later search near that configuration bounds each pair by
// it less how far the links can have moved in between (CollisionData::closest_pair): the quick
// look of the next candidate path measures a small step away, and there the remembered bounds are
// far tighter than the shapes' spheres and capsules.
struct DistanceMemory {
  JointVec q;
  std::vector<double> lower;  // per CollisionModel::pairs() entry, m; empty: nothing learnt yet
  bool signed_depth = false;  // what the distances measured (a contact reads 0 unless signed)
  // Where each link was (its bounding sphere's world centre and its body's rotation): the two
  // placements bound how far any of its points has moved, whatever the path in between.
  std::vector<Vec3> centre;
  std::vector<Mat3> rotation;
};

class ClearanceProxy;

class CollisionModel {
 public:
  // Throws std::invalid_argument for a link on a body the model does not have, or a shape with a
  // non-positive size. `allowed` are the link pairs that self-collision skips besides the
  // adjacent ones (allowed_collision_pairs() samples them).
  CollisionModel(const RobotModel& model, const Cell& cell, const AllowedPairs& allowed);
  // The same with the pairs given (another process's CollisionModel::pairs()); throws
  // std::invalid_argument for a pair that names no link or obstacle.
  CollisionModel(const RobotModel& model, const Cell& cell, std::vector<CollisionPair> pairs);
  ~CollisionModel();
  CollisionModel(const CollisionModel&) = delete;
  CollisionModel& operator=(const CollisionModel&) = delete;

  const RobotModel& model() const { return model_; }
  const Cell& cell() const { return cell_; }
  const std::vector<CollisionPair>& pairs() const { return pairs_; }
  int link_count() const { return static_cast<int>(cell_.links.size()); }
  // What a message calls pair p: "link forearm_link and mesh panel.stl", "links a and b".
  std::string describe(const CollisionPair& p) const;

  // An upper bound, in metres per radian, on how far any point of link l moves when joint k turns
  // (0 for joints after the link's body): the point's distance to joint k's origin, bounded by
  // the chain's rigid offsets and the link's bounding radius, whatever the configuration.
  double reach(int link, int joint) const { return reach_[static_cast<std::size_t>(link)][static_cast<std::size_t>(joint)]; }

  // Bounding spheres (centre in the shape's own frame before its pose, and radius).
  struct BoundingSphere {
    Vec3 centre = Vec3::Zero();
    double radius = 0;
  };
  const BoundingSphere& link_sphere(int l) const { return link_sphere_[static_cast<std::size_t>(l)]; }
  // Bounding capsules: every point of the shape within `radius` of the segment [a, b]. Long links
  // and bars are far tighter in a capsule than in a sphere, so the capsules' bound leaves out
  // most pairs the spheres cannot (bench/RESULTS.md, "Robot cell").
  struct BoundingCapsule {
    Vec3 a = Vec3::Zero(), b = Vec3::Zero();
    double radius = 0;
  };
  const BoundingCapsule& link_capsule(int l) const { return link_capsule_[static_cast<std::size_t>(l)]; }  // body frame
  const BoundingCapsule& part_capsule(int part) const { return part_capsule_[static_cast<std::size_t>(part)]; }  // world
  const BoundingSphere& part_sphere(int part) const { return part_sphere_[static_cast<std::size_t>(part)]; }  // world
  int part_count() const { return static_cast<int>(part_obstacle_.size()); }
  // The cell obstacle a part belongs to.
  int part_obstacle(int part) const { return part_obstacle_[static_cast<std::size_t>(part)]; }

  // Triangles per part of a mesh obstacle: parts of 10 cm or so on the example cell's panel, whose
  // bounding spheres leave out most link–part pairs without a query.
  static constexpr int kMeshPartTriangles = 128;

  struct Geometry;  // the FCL side (fcl_geometry.hpp)
  const Geometry& geometry() const { return *geometry_; }
  // The optimisers' cheap model of this cell (clearance_proxy.hpp), shared by every thread. It is
  // built on first use: its distance field costs FCL queries at some 10⁵ nodes, which a model
  // that only certifies (or only samples the allowed pairs) never pays.
  const ClearanceProxy& clearance_proxy() const;

 private:
  // The geometries and motion bounds; the pairs are set by the constructors.
  void build();

  RobotModel model_;
  Cell cell_;
  std::vector<CollisionPair> pairs_;
  std::vector<std::vector<double>> reach_;
  std::vector<BoundingSphere> link_sphere_, part_sphere_;
  std::vector<BoundingCapsule> link_capsule_, part_capsule_;
  std::vector<int> part_obstacle_;
  std::unique_ptr<Geometry> geometry_;
  mutable std::once_flag proxy_built_;
  mutable std::unique_ptr<const ClearanceProxy> proxy_;
};

class CollisionData {
 public:
  explicit CollisionData(const CollisionModel& model);
  ~CollisionData();
  CollisionData(const CollisionData&) = delete;
  CollisionData& operator=(const CollisionData&) = delete;

  // Places every moving link at configuration q (forward kinematics).
  void set_configuration(const JointVec& q);
  // The world origin and axis of joint k at the configuration last set (for gradients).
  const Vec3& joint_origin(int k) const { return origin_[static_cast<std::size_t>(k)]; }
  const Vec3& joint_axis(int k) const { return axis_[static_cast<std::size_t>(k)]; }
  // The distance of pair p at the configuration last set. `signed_depth`: a penetration is
  // measured (slower); otherwise any contact reads as a distance ≤ 0.
  PairDistance distance(const CollisionPair& p, bool signed_depth) const;
  // The world centre of link l's bounding sphere and its body's rotation at the configuration
  // last set.
  const Vec3& link_centre(int l) const { return link_centre_[static_cast<std::size_t>(l)]; }
  const Mat3& link_rotation(int l) const { return link_rotation_[static_cast<std::size_t>(l)]; }
  // An upper bound on how far any point of link l has moved since it was placed with its sphere's
  // centre at `centre` and its body at `rotation`, whatever the path in between.
  double displacement_since(int l, const Vec3& centre, const Mat3& rotation) const;
  // A lower bound on that distance from the shapes' bounding spheres and capsules: no FCL query,
  // a few dozen flops.
  double distance_lower_bound(const CollisionPair& p) const;
  // A lower bound on pair p's distance at the configuration last set from the planes of its mesh
  // part's triangles (triangle_bound.hpp), without an FCL query; −inf for a pair it does not
  // bound (two links, a primitive obstacle, a link that is a mesh).
  double mesh_distance_lower_bound(const CollisionPair& p) const;
  // The pair of least (distance − required) at the configuration last set, found by exact queries
  // in the order of the pairs' lower bounds until no remaining pair can be closer; -1 without
  // pairs. `d` receives its distance. With `enough`, the search also stops once every remaining
  // bound is at least `enough`: a margin below it is still exact, and otherwise the pair returned
  // is the closest measured so far (-1 when none was), every margin being at least `enough`.
  // With `memory` (of an earlier search of the same kind), its bounds join the shapes' bounds,
  // and the memory then holds what this search learnt.
  int closest_pair(bool signed_depth, PairDistance& d, double enough = std::numeric_limits<double>::infinity(),
                   DistanceMemory* memory = nullptr) const;
  // d(distance)/dq of pair p from its witness points (zero when they coincide).
  JointVec distance_gradient(const CollisionPair& p, const PairDistance& d) const;
  // The least (distance − required) over every pair at the configuration last set, as the
  // model's ClearanceProxy approximates it (no FCL query), and its gradient in q (when given).
  double approximate_margin(JointVec* gradient) const;

  const CollisionModel& model() const { return model_; }
  long queries() const { return queries_; }
  // Wall time spent placing links and in the distance searches (the bounds, their order and FCL's
  // queries), for the cost figures (bench/).
  double seconds() const { return seconds_; }

 private:
  // An upper bound on how far any point of link l has moved since the memory's configuration.
  double link_displacement(int l, const DistanceMemory& memory) const;

  struct Objects;
  const CollisionModel& model_;
  std::unique_ptr<Objects> objects_;
  JointVec q_;  // the configuration last set
  std::vector<Vec3> origin_, axis_;
  std::vector<Vec3> link_centre_;  // world centres of the links' bounding spheres
  std::vector<Mat3> link_rotation_;  // world rotations of the links' bodies
  std::vector<Vec3> link_axis_a_, link_axis_b_;  // world ends of the links' capsule segments
  mutable std::vector<std::pair<double, int>> order_;  // closest_pair's scratch
  mutable std::vector<double> link_motion_;              // closest_pair's scratch: per link, m
  mutable std::vector<bool> planes_tried_;               // closest_pair's scratch: per pair
  mutable long queries_ = 0;
  mutable double seconds_ = 0.0;
  mutable int timing_ = 0;  // the Stopwatches running on seconds_
};

// The link pairs MoveIt's setup assistant would allow: adjacent bodies (and links on one body),
// the cell's `allow` list, and every pair that is in contact in none of `samples` random
// configurations within the joint limits (seeded, deterministic) — such a pair cannot meet in
// practice, and skipping it saves most self-collision queries. Pairs in contact in every sample
// (always touching by construction) are allowed too. Throws std::invalid_argument for an `allow`
// entry that names no link.
AllowedPairs allowed_collision_pairs(const RobotModel& model, const Cell& cell, int samples, unsigned seed);

}  // namespace robotour
