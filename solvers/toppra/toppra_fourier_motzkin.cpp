// Fourier–Motzkin elimination of one backward-pass stage (Toppra::eliminate_pairs, toppra.hpp):
// every pair of a row bounding y from below and one bounding it from above gives a bound on x.
// The exact projection in O(rows²) per stage: the fallback where the envelope walk cannot decide
// (an unbounded end) and, at every stage, the reference it is tested against (tests/support/toppra_reference.hpp).
#include <cmath>

#include "solvers/toppra/toppra.hpp"
#include "solvers/toppra/toppra_stage.hpp"

namespace robotour {

void Toppra::eliminate_pairs(const Row* lower, const std::int8_t* lower_row, int nl, const Row* upper,
                             const std::int8_t* upper_row, int nu, StageBounds& bounds) {
  for (int i = 0; i < nl; ++i)
    for (int j = 0; j < nu; ++j) {
      const Row& l = lower[i];
      const Row& u = upper[j];
      // l: l.p·y + l.q·x ≤ l.r with l.p < 0, u: u.p > 0; y drops out of u.p·l − l.p·u.
      const double e = u.p * l.q - l.p * u.q;
      const double r = u.p * l.r - l.p * u.r;
      bounds.bound_x(e, r, std::abs(u.p * l.r) + std::abs(l.p * u.r),
                     BoundSource{BoundSource::Kind::crossing, lower_row[i], upper_row[j]});
    }
}

}  // namespace robotour
