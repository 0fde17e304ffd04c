#pragma once
// Deterministic derivative-free local search for the path-shape problem (docs/path_optimisers.md): a generalised
// pattern search over the 2·dof scaled Hermite end slopes y ∈ [−1, 1]^(2·dof). T*(u) has kinks where the
// active constraint set changes and its finite-difference gradients are unreliable there; a
// pattern search needs only comparisons of values and stays cheap per step (one TOPP-RA solve per
// trial point, no linear algebra), so it converges on kinks where a quasi-Newton step stalls.
//
// One iteration ("poll") tries the points y ± h·d for the directions d of a basis, the last
// successful direction first, and takes the first strict improvement (opportunistic polling).
// The basis alternates between the coordinate axes and a Householder rotation of them driven by
// a Halton sequence (OrthoMADS-style), so that the directions probed become dense as h → 0 and a
// descent cone between the axes is found at a kink. After a success the same move is repeated
// with doubled length while it keeps improving (speculative search step), and h may grow by
// `expansion`; h is halved after `failed_polls_per_halving` consecutive failed polls. The
// defaults (no growth, halve after every failure) were the fastest at equal gain on the transfer
// benchmark: the speculative step already covers long moves. The search has converged when h < min_step.
// Constraints are handled by the extreme barrier: the objective returns +inf for an infeasible
// point, and points outside the box are not evaluated at all.
#include <limits>

#include <Eigen/Core>

namespace robotour {

// Points of up to kMaxSearchDimension coordinates (2·kMaxDof slopes); the dimension is the start
// point's size.
inline constexpr int kMaxSearchDimension = 14;
using SearchPoint = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSearchDimension, 1>;

// The function being minimised. It is told the incumbent value: a point whose value is not below
// it cannot be accepted, so the objective may return any value ≥ incumbent for it without finishing
// an expensive feasibility check (the transfer objective checks the plane on the fine grid only
// for improving points). +inf marks an infeasible point.
class SearchObjective {
 public:
  virtual ~SearchObjective() = default;
  virtual double value(const SearchPoint& y, double incumbent) = 0;
};

struct PatternSearchSettings {
  double initial_step = 0.125;  // poll length h at the start, in scaled units (box half-width 1)
  double max_step = 0.5;        // h never grows beyond this
  double min_step = 1e-3;       // converged once h < min_step
  double expansion = 1.0;       // h ← min(expansion·h, max_step) after a successful poll
  bool rotate_basis = true;     // alternate coordinate and rotated poll bases
  int failed_polls_per_halving = 1;  // consecutive failed polls before h is halved
};

class PatternSearch {
 public:
  PatternSearch(SearchObjective& objective, const PatternSearchSettings& settings);

  // Evaluates the start point (clamped into the box); false when it is infeasible, in which case
  // run() does nothing (the extreme barrier gives no direction out of an infeasible region).
  bool start(const SearchPoint& y0);
  // Polls until converged or `max_evaluations` more objective evaluations have been spent.
  // May be called again with a fresh budget to continue the same search.
  void run(int max_evaluations);

  bool feasible() const { return value_ < kInf; }
  bool converged() const { return step_ < settings_.min_step; }
  const SearchPoint& point() const { return point_; }
  double value() const { return value_; }
  double step() const { return step_; }
  int evaluations() const { return evaluations_; }
  int iterations() const { return iterations_; }  // polls

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Evaluates y (counted) unless it leaves the box; true when it improves on the incumbent,
  // which then moves there.
  bool try_point(const SearchPoint& y);
  bool poll();
  void extend(const SearchPoint& move);
  void rotated_direction(int column, SearchPoint& d) const;

  int dimension() const { return static_cast<int>(point_.size()); }

  SearchObjective& objective_;
  PatternSearchSettings settings_;
  SearchPoint point_;
  double value_ = kInf;
  double step_ = 0.0;
  SearchPoint last_direction_;
  bool has_last_direction_ = false;
  SearchPoint halton_;  // unit vector of the current rotated basis
  int evaluations_ = 0;
  int iterations_ = 0;
  int failed_polls_ = 0;  // consecutive
  int budget_end_ = 0;  // evaluations_ value at which run() stops
};

}  // namespace robotour
