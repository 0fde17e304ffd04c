#pragma once
// Where a verified trajectory can exceed a bound between the verification nodes (docs/transfer.md,
// "Between the nodes"). Inside a coarse interval the time law is smooth (constant s̈ = a_k, ṡ²
// linear in s), and so are every joint's torque τ_j(s) and speed q'_j(s)·ṡ(s). A bound that holds
// at the fine nodes can still be exceeded at an interior maximum of |τ_j| or |q̇_j|, by about
// f''·Δs²/8: up to 2.3e-5 of the bound on the shipped tasks, enough to break
// "|τ| ≤ τ_b at every sample" of trajectory.csv.
//
// locate_interior_peaks finds those maxima from the node values alone: a parabola through three
// consecutive nodes, evaluated with one coarse interval's time law, gives the position and height
// of an interior extremum to O(Δs³). The verification then evaluates the true dynamics there
// (refine_peak) and lets those samples enter the stretch α like the nodes.
#include <span>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/robot_model.hpp"

namespace robotour {

// τ_j at a check point whose path terms are m, c, v, g (path_grid.hpp), with ṡ² = xs (root = ṡ),
// s̈ = acc, under the time scale b = 1/α: inertial terms scale by b², viscous friction by b.
inline double scaled_torque(double m, double c, double v, double g, double xs, double root, double acc, double b) {
  return (m * acc + c * xs) * b * b + v * root * b + g;
}

// A peak candidate: the vertex's path parameter, the coarse interval whose time law holds there,
// and the joint and quantity that peak.
struct PeakProbe {
  double s;
  int interval;
  int joint;
  bool torque;  // false: the joint speed
};

// The vertices of node parabolas of every joint's torque (at time scale b = 1/α) and speed that
// lie inside a coarse interval, are maxima of |τ_j| or |q̇_j|, and reach within kPeakScreen of
// the bound. `fine` refines the profile's grid (x on N + 1 nodes, a on N intervals). Appends to `out`.
// `knot_nodes`: the coarse nodes that are knots of the path (hermite_path.hpp; empty for the
// cubic): the path dynamics have a kink there, and no parabola is laid across one.
void locate_interior_peaks(const RobotModel& model, const PathGrid& fine, std::span<const double> x,
                           std::span<const double> a, double b, std::vector<PeakProbe>& out,
                           std::span<const int> knot_nodes = {});

// The path dynamics and time law at one path parameter, as a fine-grid node has them.
struct PathSample {
  double s = 0.0;
  double xs = 0.0;   // ṡ², linear in s inside the interval
  double acc = 0.0;  // s̈ of the interval
  JointVec dq, m, c, v, g;
};

// The sample at s inside coarse interval k of the profile (x, a).
PathSample sample_path(const RobotModel& model, const HermitePath& path, std::span<const double> x,
                       std::span<const double> a, int k, double s);

// Refines a probe with the true dynamics: samples at the probe and a quarter of a fine spacing
// either side, then at the vertex of the parabola through those three, all clamped to the
// interval. Appends the four samples to `out` (each one is a valid check point).
void refine_peak(const RobotModel& model, const HermitePath& path, std::span<const double> x,
                 std::span<const double> a, int fine_intervals, const PeakProbe& probe, double b,
                 std::vector<PathSample>& out);

}  // namespace robotour
