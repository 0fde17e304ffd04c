#pragma once
// The reference kernels of the TOPP-RA solver, for the tests and benchmarks only (the solver's
// interface has one elimination and one polish):
// - the elimination: every stage's y eliminated by Fourier–Motzkin over every pair of a lower and
//   an upper row (Toppra::eliminate_pairs, O(rows²) per stage), where the solver walks the
//   envelopes and pairs the rows only where the walk cannot decide;
// - the polish: the primal log-barrier method alone (Toppra::polish_barrier, 6–10× slower), where
//   the solver runs the primal–dual method and falls back on the barrier method only where the
//   primal–dual method does not converge.
// test_toppra checks that each gives the solver's results; bench_transfer times them side by side.
#include "solvers/toppra/toppra.hpp"

namespace robotour {

struct ToppraReference {
  // A solver that eliminates every stage by pairs of rows.
  static Toppra fourier_motzkin() {
    Toppra t;
    t.every_stage_by_pairs_ = true;
    return t;
  }
  // A solver that polishes by the barrier method alone.
  static Toppra barrier_polish() {
    Toppra t;
    t.polish_by_barrier_only_ = true;
    return t;
  }
};

}  // namespace robotour
