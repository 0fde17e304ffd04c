#pragma once
// Builds a RobotModel from a URDF file (urdfdom): the serial chain from a base link to a tip link,
// three revolute positioning joints, every other joint locked, the inertias of everything each
// positioning joint carries lumped into its link. Bad input throws InputError naming the file.
#include <map>
#include <string>
#include <vector>

#include "solvers/collision/cell.hpp"
#include "solvers/robot/robot_model.hpp"

namespace robotour {

struct UrdfChainSpec {
  std::string file;
  std::string base_link;            // empty: the URDF's root link
  std::string tip_link;             // empty: the only leaf below base_link (error if the tree branches)
  std::vector<std::string> joints;  // the 3 positioning joints, base to tip; empty = the 3 first revolute
                                    // or continuous joints on the chain
  std::map<std::string, double> locked;  // other movable joints' fixed values (rad or m), default 0
};

// The world frame is base_link's frame (gravity −9.81 m/s² along its z). Joint limits, effort
// (→ torque limit) and velocity come from the URDF; a continuous joint has no position limits.
// The tip is the origin of tip_link. Links before the first positioning joint ride on the base and
// are ignored; every link after it (side branches and links beyond the tip included) is lumped
// into the link of the last positioning joint before it, with locked joints at their values.
// URDF <dynamics> damping/friction is not used (it is usually a simulator stability setting, not
// identified friction): a job gives friction explicitly.
// Not thread-safe while parsing: urdfdom reports through console_bridge's global output handler,
// which this function borrows to put urdfdom's own error text into the InputError.
RobotModel load_urdf_model(const UrdfChainSpec& spec);

// The <collision> elements (box, cylinder, sphere, STL mesh, each at its <origin>) of every link
// of the arm load_urdf_model(spec) builds, in model order: the base link and what hangs below it
// up to the first positioning joint ride on kBaseBody (pose in the world, base_link's frame);
// every later link rides on the body load_urdf_model lumps it into (pose in that joint's frame),
// with locked joints at their values. Mesh files are paths relative to the URDF (or absolute, or
// file:// URIs), read by read_stl with the mesh scale; a package:// (or any other) URI is an
// InputError saying how to give the path instead. The same errors as load_urdf_model otherwise.
std::vector<LinkShape> load_urdf_link_shapes(const UrdfChainSpec& spec);

}  // namespace robotour
