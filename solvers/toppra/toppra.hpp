#pragma once
// Time-optimal parameterisation of a fixed path by reachability analysis (TOPP-RA, Pham & Pham,
// IEEE T-RO 2018) on the two-sided "interpolation" discretisation of docs/transfer.md:
//   unknowns x_k = ṡ²(s_k), k = 0..N, with x_0 = x_N = 0 and constant s̈ = a_k on [s_k, s_k+1],
//   torque bounds at BOTH ends of every interval, velocity bounds (q'_k)² x_k ≤ q̇_b² at every node.
// Writing each interval in (x, y) = (x_k, x_k+1), every constraint is a half-plane p·y + q·x ≤ r, so
// a stage of the backward pass (controllable sets K_k) is the projection of a polygon onto x. It
// is computed exactly by eliminating y: a few Newton steps on the convex, piecewise-linear gap
// between the lower and upper envelopes of the rows (project_envelope), which lands on the same
// crossing as Fourier–Motzkin elimination over every pair of a lower and an upper bound on y (the
// fallback where the walk cannot decide; tests/support/toppra_reference.hpp applies it at every stage as
// the reference the walk is tested and benchmarked against); no LP solver. The greedy forward pass then takes the
// largest x_k+1 ∈ K_k+1 reachable from x_k. That greedy profile is the optimum whenever it is the
// pointwise maximum of all feasible profiles, which the forward pass certifies node by node; on
// the two-sided scheme a row can couple x_k and x_k+1 like a bound on their sum (where |m_j| is
// small against c_j), the greedy choice is then slightly slow, and an exact interior-point polish
// (primal–dual, log-barrier as fallback; tridiagonal, O(N) per step) from the greedy profile finds
// the true optimum (tests/support/toppra_reference.hpp polishes by the barrier method alone, the
// reference the primal–dual method is tested and benchmarked against).
//
// Viscous friction adds v·ṡ = v·√x, which is not linear in x. The solver first solves without it,
// then re-solves (kViscousPasses times) with √x replaced by a bound that keeps every constraint
// conservative: the tangent of √x at the previous profile (an upper bound, √ being concave) where
// friction pushes τ towards the bound, and 0 where friction pulls τ away from it. Every profile of
// these linearised passes is feasible for the exact friction model; if one is infeasible, the
// last profile found is kept and the verification stretch α (transfer_solver) makes it exact.
//
// One algorithm per file: toppra.cpp (the driver: velocity bounds, viscous passes),
// toppra_passes.cpp (rows, backward and greedy forward pass, certificate), toppra_envelope.cpp and
// toppra_fourier_motzkin.cpp (a stage's elimination of y), toppra_polish.cpp (the polish's start
// and safeguards), toppra_primal_dual.cpp and toppra_barrier.cpp (its two methods).
#include <cstdint>
#include <span>
#include <vector>

#include "solvers/path/path_grid.hpp"
#include "solvers/robot/robot_model.hpp"

namespace robotour {

enum class ToppraStatus {
  ok,
  not_startable,   // x_0 = 0 is not controllable: the path cannot start from rest
  empty_set,       // the controllable set of a stage is empty (no admissible speed)
  stalled,         // the profile drops to zero speed over a whole interior interval
  unbounded,       // no constraint bounds the speed somewhere (a degenerate, stationary path)
};
const char* to_string(ToppraStatus s);

struct ToppraResult {
  ToppraStatus status = ToppraStatus::empty_set;
  int stage = -1;  // the stage (interval index) where a failure was detected
  double time = 0.0;  // T = Σ 2Δs / (√x_k + √x_k+1), valid when ok
  bool polished = false;  // the greedy profile was not certified optimal and was polished
  bool ok() const { return status == ToppraStatus::ok; }
};

// T = Σ 2Δs / (√x_k + √x_k+1) for a profile on a uniform grid of x.size() − 1 intervals.
double profile_time(std::span<const double> x);

class Toppra {
 public:
  static constexpr int kViscousPasses = 2;
  static constexpr int kRowsPerJoint = 4;  // 2 ends × 2 sides (order: build_rows)
  static constexpr int kMaxRowsPerStage = kRowsPerJoint * kMaxDof;

  // Which constraint set a bound of the last solve_pass (toppra_sensitivity.hpp differentiates
  // the greedy profile along these active branches). Row indices are stage rows 0..rows_per_stage()−1
  // in build_rows' order; rows_per_stage() stands for the bound y ∈ K_k+1 itself (upper: y ≤ hi_k+1,
  // lower: y ≥ lo_k+1).
  struct BoundSource {
    enum class Kind : std::int8_t { zero, velocity, pure_row, crossing };
    Kind kind = Kind::zero;  // zero: the constant 0 (x ≥ 0, or K_N = {0})
    std::int8_t lower = -1;  // pure_row: the row; crossing: the row bounding y from below
    std::int8_t upper = -1;  // crossing: the row bounding y from above
  };
  // Where x_k+1 of the greedy forward pass comes from: a stage-k row (0..rows_per_stage()−1), or
  // kFromHi / kFromLo (the ends of K_k+1).
  static constexpr std::int8_t kFromHi = -1, kFromLo = -2;

  // Solves on the grid's N intervals with the model's torque and velocity bounds. Reuses buffers.
  // exact = false skips the polish: the greedy profile is then feasible but, where it is not
  // certified, slower than the optimum (typically ~1e-4 or less; a few percent seen on profiles
  // that stall at zero speed inside the path), a cheap objective for the path optimiser.
  ToppraResult solve(const RobotModel& model, const PathGrid& grid, bool exact = true);

  // Profile of the last successful solve: x_k (N + 1 values) and a_k (N values).
  std::span<const double> x() const { return {x_.data(), static_cast<std::size_t>(n_ + 1)}; }
  std::span<const double> a() const { return {a_.data(), static_cast<std::size_t>(n_)}; }
  // The active structure of the last pass: K_k's ends (N + 1 each) and the forward steps (N).
  std::span<const BoundSource> hi_sources() const { return {hi_src_.data(), static_cast<std::size_t>(n_ + 1)}; }
  std::span<const BoundSource> lo_sources() const { return {lo_src_.data(), static_cast<std::size_t>(n_ + 1)}; }
  std::span<const std::int8_t> step_sources() const { return {step_src_.data(), static_cast<std::size_t>(n_)}; }
  // Torque rows per stage of the last solve: kRowsPerJoint per joint.
  int rows_per_stage() const { return rows_per_stage_; }

 private:
  struct Row {
    double p, q, r;  // p·y + q·x ≤ r
  };
  // One backward and forward pass (and the polish), dispatched once on the joint count to
  // solve_pass<kDof>, whose row loops and stage arrays then have compile-time sizes.
  ToppraResult run_pass(const RobotModel& model, const PathGrid& grid, bool with_viscous, bool exact);
  template <int kDof>
  ToppraResult solve_pass(const RobotModel& model, const PathGrid& grid, bool with_viscous, bool exact);
  // Which lines set the ends: indices into (lr, lq) and (ur, uq), −1 where an end was not moved.
  struct EnvelopeCrossings {
    int xl_lower = -1, xl_upper = -1, xu_lower = -1, xu_upper = -1;
  };
  static bool project_envelope(const double* ur, const double* uq, int nu, const double* lr, const double* lq, int nl,
                               double& xl, double& xu, bool& empty, EnvelopeCrossings& crossings);
  // A stage's interval for x while its rows are applied (toppra_stage.hpp).
  struct StageBounds;
  // Fourier–Motzkin: every pair of a lower row (p < 0) and an upper row (p > 0) bounds x.
  static void eliminate_pairs(const Row* lower, const std::int8_t* lower_row, int nl, const Row* upper,
                              const std::int8_t* upper_row, int nu, StageBounds& bounds);
  bool polish(int n);
  bool polish_primal_dual(int n, double greedy_time);
  void polish_barrier(int n, double greedy_time);
  void centre(int n, double t, double tolerance);
  bool strictly_feasible(int n, const double* v) const;
  double barrier_value(int n, const double* v, double t) const;
  void add_time_derivatives(int n, const double* x, double weight, double* grad, double* diag, double* off) const;
  template <int kDof>
  void build_rows(const RobotModel& model, const PathGrid& grid, int k, bool with_viscous, Row* rows) const;

  int n_ = 0;
  int rows_per_stage_ = 0;
  std::vector<double> lo_, hi_;        // controllable sets K_k = [lo_k, hi_k]
  std::vector<double> x_, a_;          // the profile
  std::vector<double> x_vel_;          // velocity bound on x per node
  std::vector<double> tan0_, tan1_;    // √x ≤ tan0 + tan1·x per node (viscous passes)
  std::vector<double> saved_x_, saved_a_;  // previous viscous pass, kept if the next one fails
  std::vector<Row> up_rows_;           // per stage: the rows bounding y from above, divided by p (forward pass)
  std::vector<int> up_count_;
  std::vector<std::int8_t> up_index_;  // per stage: the stage row of each of up_rows_
  std::vector<Row> all_rows_;          // per stage: every row (the exact polish needs them all)
  std::vector<BoundSource> hi_src_, lo_src_;  // active structure (see hi_sources)
  std::vector<std::int8_t> step_src_;
  std::vector<double> grad_, diag_, off_, step_, trial_, greedy_, start_;  // polish workspace
  std::vector<double> pivots_;                                             // primal–dual normal matrix
  struct PdRow {  // primal–dual state of one stage row: slack, multiplier, steps, target, 1/slack
    double s, lambda, ds, dl, target, inv_s;
  };
  struct PdNode {  // ... and of one node's bounds x ≥ 0 (lo) and x ≤ x_vel (hi)
    double s_lo, l_lo, ds_lo, dl_lo, t_lo, inv_lo;
    double s_hi, l_hi, ds_hi, dl_hi, t_hi, inv_hi;
    bool has_hi;
  };
  std::vector<PdRow> pd_rows_;
  std::vector<PdNode> pd_nodes_;
  std::vector<double> node_rhs_, node_diag_, node_off_, node_step_;  // primal–dual, by node
  // The references, set by the tests' and benchmarks' ToppraReference (tests/support/toppra_reference.hpp)
  // only: the elimination of every stage by pairs, and the polish by the barrier method alone.
  friend struct ToppraReference;
  bool every_stage_by_pairs_ = false;
  bool polish_by_barrier_only_ = false;
};

}  // namespace robotour
