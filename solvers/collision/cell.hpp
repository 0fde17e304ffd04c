#pragma once
// The robot cell as plain data (docs/collision.md): the obstacle planes, the solid obstacles
// (boxes, cylinders, spheres, triangle meshes), the robot's link geometry and the pairs of links
// that may touch. It is built once per job (io/ reads it from the job file, the URDF and STL
// files) and shared read-only by every thread; the per-thread collision state lives beside it in
// CollisionData (collision_model.hpp), the split Pinocchio makes between GeometryModel and
// GeometryData. The viewer draws the same shapes the collision check uses.
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

// A rigid placement: x_parent = rotation · x_local + translation.
struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();
  Pose then(const Pose& child) const { return {rotation * child.rotation, rotation * child.translation + translation}; }
  Vec3 apply(const Vec3& x) const { return rotation * x + translation; }
};
// The URDF convention: fixed-axis roll about x, then pitch about y, then yaw about z.
Mat3 rotation_from_rpy(const Vec3& rpy);

// Centred on the local origin, edges along the local axes, metres.
struct Box {
  Vec3 size = Vec3::Zero();
};
// Axis along local z, centred on the local origin.
struct Cylinder {
  double radius = 0.0;
  double length = 0.0;
};
struct Sphere {
  double radius = 0.0;
};
// A triangle mesh in its local frame (scale already applied). `closed`: every edge is shared by
// exactly two triangles, so the mesh bounds a solid; an open mesh is a surface, and only its
// distance (not containment) is meaningful.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  bool closed = false;
  std::string source;  // the file it was read from, for messages
};
using Shape = std::variant<Box, Cylinder, Sphere, std::shared_ptr<const TriangleMesh>>;

// A solid obstacle, fixed in the world.
struct CellObstacle {
  std::string name;  // "box 2", "mesh panel.stl", ...: what messages and the report call it
  Shape shape;
  Pose pose;         // local → world
};

// Which rigid body of the model a link shape rides on: kBaseBody (fixed to the world, before the
// first moving joint) or the index j of the moving joint whose body carries it (the URDF links that
// RobotModel lumps into joint j's body).
inline constexpr int kBaseBody = -1;
struct LinkShape {
  std::string link;  // the URDF link name ("tool" for the tool cylinder)
  int body = kBaseBody;
  Shape shape;
  Pose pose;         // local → the body's joint frame (the world for kBaseBody)
};

struct CollisionSettings {
  bool enabled = false;     // a `collision` section (or a solid obstacle) is present
  bool self = true;         // links that are not adjacent must not touch
  double clearance = 0.0;   // m: least distance between the arm (links and tool) and any solid obstacle
  std::vector<std::pair<std::string, std::string>> allow;  // extra link pairs that may touch
  // Sampled stops tried for a pair that no single path clears (0: no detours). On the example
  // cell's 100 neighbour pairs 16 and 32 both found detours for 2 of the 3 such pairs, at 13 %
  // more CPU than none (bench/RESULTS.md, "Robot cell"): the cap on solved stops bounds the cost,
  // and more samples reach the wider boxes.
  int detour_samples = 32;
};

struct Cell {
  std::vector<PlaneObstacle> planes;     // keep the tool tip and flange out (path_geometry.hpp)
  std::vector<CellObstacle> obstacles;   // keep the whole arm out, with settings.clearance
  std::vector<LinkShape> links;          // the robot's collision geometry, the tool included
  CollisionSettings settings;
  // Whether transfers need the whole-arm check: solid obstacles, or self-collision with geometry.
  bool checks_collision() const { return settings.enabled && !links.empty(); }
};

}  // namespace robotour
