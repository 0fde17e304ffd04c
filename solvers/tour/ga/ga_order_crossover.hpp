#pragma once
// Order crossover (OX1) on cluster orders: the child keeps a random slice of parent A in place
// and fills the other positions with the remaining clusters in parent B's order.
#include <vector>

#include "solvers/tour/ga/ga_rng.hpp"

namespace robotour {

std::vector<int> order_crossover(const std::vector<int>& a, const std::vector<int>& b, GaRng& rng);

}  // namespace robotour
