// OX1 order crossover.
#include "solvers/tour/ga/ga_order_crossover.hpp"

#include <algorithm>

namespace robotour {

std::vector<int> order_crossover(const std::vector<int>& a, const std::vector<int>& b, GaRng& rng) {
  const int n = static_cast<int>(a.size());
  if (n < 3) return a;
  int lo = rng.below(n), hi = rng.below(n);
  if (lo > hi) std::swap(lo, hi);
  std::vector<int> child(a.size(), -1);
  std::vector<char> used(a.size(), 0);  // clusters are 0..n-1
  for (int i = lo; i <= hi; ++i) {
    child[static_cast<std::size_t>(i)] = a[static_cast<std::size_t>(i)];
    used[static_cast<std::size_t>(a[static_cast<std::size_t>(i)])] = 1;
  }
  int write = (hi + 1) % n;
  for (int t = 0; t < n; ++t) {
    const int c = b[static_cast<std::size_t>((hi + 1 + t) % n)];
    if (used[static_cast<std::size_t>(c)]) continue;
    child[static_cast<std::size_t>(write)] = c;
    write = (write + 1) % n;
  }
  return child;
}

}  // namespace robotour
