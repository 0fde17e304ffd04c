#pragma once
// The reference elimination of the TOPP-RA backward pass, for the tests and benchmarks only (the
// solver's interface has one elimination): every stage's y eliminated by Fourier–Motzkin over
// every pair of a lower and an upper row (Toppra::eliminate_pairs, O(rows²) per stage), where the
// solver walks the envelopes and pairs the rows only where the walk cannot decide. test_toppra
// checks that the two give the same controllable sets; bench_transfer times them side by side.
#include "solvers/toppra/toppra.hpp"

namespace robotour {

struct ToppraReference {
  // A solver that eliminates every stage by pairs of rows.
  static Toppra fourier_motzkin() {
    Toppra t;
    t.every_stage_by_pairs_ = true;
    return t;
  }
};

}  // namespace robotour
