#pragma once
// Verification of a candidate path (docs/transfer.md, "Verification"): the path's geometry on
// the fine grid, TOPP-RA on the coarse grid (exact), and the smallest time stretch α ≥ 1 that
// makes the coarse profile respect every torque and velocity bound on a grid check_factor × finer.
// The result is a value, the verified profile, that the trajectory sampler uses as it is.
//
// For a model without friction the minimum time of a path equals that of the same path run
// backwards, and the verification makes it so exactly: it always solves the canonical direction
// (the end point that is lexicographically smaller first) and reverses the profile when asked for
// the other one, so T(a→b) and T(b→a) are the same bits.
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/toppra/toppra.hpp"
#include "solvers/transfer/path_geometry.hpp"

namespace robotour {

// How much the TOPP-RA profile must be slowed down to respect every bound on a fine grid.
struct TimeStretch {
  bool feasible = false;   // false: gravity (and Coulomb friction) alone breaks a torque bound
  double alpha = 1.0;      // time scale ≥ 1
  double max_torque_ratio = 0.0;    // max |τ_j| / τ_b,j over the checked points, after α
  double max_velocity_ratio = 0.0;  // max |q̇_j| / q̇_b,j, after α
  int joint = -1;          // when infeasible: the joint and the path parameter where it happens
  double s = 0.0;
};

// Evaluates the trajectory given by the coarse profile (x on N + 1 nodes, constant s̈ = a_k per
// interval) at every point of `fine` (N·F intervals: both ends of each coarse interval are checked
// with that interval's s̈) and at the interior maxima of |τ_j| and |q̇_j| that come near a bound
// between those points (interior_peaks.hpp: located from the nodes, evaluated on `path` itself),
// and returns the smallest α ≥ 1 such that the time-scaled trajectory s(t/α) satisfies |τ| ≤ τ_b
// and |q̇| ≤ q̇_b at every checked point. Under the stretch the inertial terms scale by 1/α²,
// viscous friction by 1/α, gravity and Coulomb friction not at all.
// Where a sample leaves the bounds and re-enters as α grows (only possible with viscous
// friction), α is the smallest value with every larger stretch feasible too.
TimeStretch stretch_to_bounds(const RobotModel& model, const HermitePath& path, const PathGrid& fine,
                              std::span<const double> x, std::span<const double> a);

// A verified path: its time law on the coarse grid (in the path's own direction), the stretch
// and the bound ratios after it. feasible = false says why in `message`.
struct VerifiedProfile {
  bool feasible = false;
  double time = 0.0;         // α · coarse_time, seconds (valid when feasible)
  double coarse_time = 0.0;  // TOPP-RA time on the coarse grid, before α (0 when TOPP-RA failed)
  double alpha = 1.0;
  double max_torque_ratio = 0.0;
  double max_velocity_ratio = 0.0;
  std::vector<double> x;  // ṡ² at the N + 1 coarse nodes
  std::vector<double> a;  // s̈ on the N coarse intervals
  std::string message;
};

// True when a → b is the direction a symmetric model solves (a before b lexicographically).
bool is_canonical_direction(const JointVec& a, const JointVec& b);

class Verifier {
 public:
  Verifier(const RobotModel& model, const PathGeometry& geometry, int grid, int check_factor);

  // What the caller already knows about the path's geometry.
  enum class Geometry {
    unchecked,  // run the certified check (PathGeometry::certified_violation on the fine grid)
    certified,  // the caller ran that same check on the same fine grid and it passed
  };
  // Verifies `path` as described above. Reuses its workspaces; not thread-safe.
  // With a finite `cutoff`, a path whose coarse TOPP-RA time is already ≥ cutoff is returned as
  // not feasible (message "not faster than the cutoff") without the fine-grid stretch: α ≥ 1, so
  // its verified time could not be below the cutoff. A caller that only needs to know whether a
  // path beats a time saves the fine grid (the larger half of a verification) on the losers.
  VerifiedProfile verify(const HermitePath& path, Geometry geometry = Geometry::unchecked,
                         double cutoff = std::numeric_limits<double>::infinity());

  int grid() const { return grid_; }
  int fine_intervals() const { return grid_ * check_factor_; }
  bool symmetric() const { return symmetric_; }

 private:
  VerifiedProfile verify_in_direction(const HermitePath& path, Geometry geometry, double cutoff);

  const RobotModel& model_;
  const PathGeometry& geometry_;
  int grid_, check_factor_;
  bool symmetric_;
  FusedPathDynamics kernel_;  // the model's constants, built once
  PathGrid coarse_, fine_;
  Toppra toppra_;
};

}  // namespace robotour
