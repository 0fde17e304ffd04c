#pragma once
// The default path optimiser: the pattern search of pattern_search.hpp on the slopes scaled by
// the box half-widths, with a repair phase for a start that crosses a plane or leaves the joint
// limits (the extreme barrier gives the search no direction out of an infeasible region, so the
// geometric violation is minimised first, without TOPP-RA).
#include "solvers/transfer/path_optimizer.hpp"
#include "solvers/transfer/pattern_search.hpp"

namespace robotour {

class PatternPathOptimizer final : public PathShapeOptimizer {
 public:
  OptimizerRun run(SlopeEvaluator& objective, const Slopes& start, const OptimizerLimits& limits) override;
};

}  // namespace robotour
