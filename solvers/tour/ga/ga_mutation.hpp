#pragma once
// Mutations of a cyclic order: the double bridge (a 4-opt move that 2-opt/Or-opt cannot undo in
// one step, the classic kick of iterated local search), and a random segment reversal. Both are
// direction-agnostic on symmetric tours; on the doubled embedding they act on city orders.
#include <vector>

#include "solvers/tour/ga/ga_rng.hpp"

namespace robotour {

void double_bridge(std::vector<int>& order, GaRng& rng);
void reverse_random_segment(std::vector<int>& order, GaRng& rng);

}  // namespace robotour
