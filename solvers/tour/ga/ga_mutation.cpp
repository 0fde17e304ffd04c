// Double-bridge and segment-reversal mutations.
#include "solvers/tour/ga/ga_mutation.hpp"

#include <algorithm>

namespace robotour {

void double_bridge(std::vector<int>& order, GaRng& rng) {
  const int n = static_cast<int>(order.size());
  if (n < 8) {
    reverse_random_segment(order, rng);
    return;
  }
  // Cut points 0 < p1 < p2 < p3 < n: A B C D → A C B D.
  int cuts[3];
  do {
    for (int& c : cuts) c = 1 + rng.below(n - 1);
    std::sort(cuts, cuts + 3);
  } while (cuts[0] == cuts[1] || cuts[1] == cuts[2]);
  std::vector<int> out;
  out.reserve(order.size());
  const auto copy = [&](int from, int to) { out.insert(out.end(), order.begin() + from, order.begin() + to); };
  copy(0, cuts[0]);
  copy(cuts[1], cuts[2]);
  copy(cuts[0], cuts[1]);
  copy(cuts[2], n);
  order.swap(out);
}

void reverse_random_segment(std::vector<int>& order, GaRng& rng) {
  const int n = static_cast<int>(order.size());
  if (n < 3) return;
  int lo = rng.below(n), hi = rng.below(n);
  if (lo > hi) std::swap(lo, hi);
  std::reverse(order.begin() + lo, order.begin() + hi + 1);
}

}  // namespace robotour
