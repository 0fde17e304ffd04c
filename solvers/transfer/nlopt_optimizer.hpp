#pragma once
// The path optimiser: NLopt's SLSQP (sequential quadratic programming) with the exact gradient of
// T*(u) (toppra_sensitivity.hpp) and the path geometry as sampled inequality constraints
// (sampled_constraints.hpp).
#include <nlopt.hpp>

#include "solvers/transfer/path_optimizer.hpp"

namespace robotour {

class NloptPathOptimizer final : public PathShapeOptimizer {
 public:
  // SLSQP asks for gradients it never reads (at the rejected first point of a line search);
  // `skip_unread` leaves out those it certainly does not read (slsqp_line_search.hpp), with the
  // same iterates to the bit. `every` computes them all (the tests compare the two).
  enum class Gradients { skip_unread, every };
  explicit NloptPathOptimizer(Gradients gradients = Gradients::skip_unread)
      : skip_unread_(gradients == Gradients::skip_unread) {}
  // In a robot cell the run goes first without the collision rows (most transfers keep clear of
  // the cell without being told, and the rows cost most of a cell's CPU); only where its fastest
  // point collides is the start run again with them, and the better certified result kept.
  OptimizerRun run(SlopeEvaluator& objective, const Slopes& start, const OptimizerLimits& limits) override;

 private:
  OptimizerRun run_once(SlopeEvaluator& objective, const Slopes& start, const OptimizerLimits& limits, bool collision_rows);
  bool skip_unread_;
};

}  // namespace robotour
