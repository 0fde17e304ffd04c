#pragma once
// The transfer results between configurations, plus where each came from. Two layouts:
//  - dense: every K×K cell, slot a·K + b (sequence.matrix: dense);
//  - sparse: only the listed pairs, CSR rows (row_start/column) sorted by successor, so memory
//    is O(pairs), not O(K²) (sequence.matrix: sparse; docs/sequencer.md).
// Both answer index()/at() the same way, so everything downstream reads either.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

// One inverse-kinematics solution of one task point: a node of the (generalised) TSP.
struct Configuration {
  int point = 0;        // 0-based task point index (the cluster)
  std::string branch;   // IK branch name (front_up, ...)
  JointVec q;  // one angle per joint
};

using ConfigPair = std::pair<int, int>;  // (from, to) configuration indices

struct TransferMatrix {
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  int size = 0;                         // K configurations
  std::vector<TransferResult> results;  // one per slot; pairs within one point are never used
  std::vector<std::uint8_t> solved;     // 1 where results holds a real result
  std::vector<std::uint8_t> from_cache;
  // Sparse layout only (empty when dense): the pairs of row a are slots row_start[a] ..
  // row_start[a + 1], their successors column[slot] in increasing order; on_demand[slot] = 1 for
  // a pair a tour needed outside the candidate set (solved after the candidates).
  std::vector<std::size_t> row_start;
  std::vector<int> column;
  std::vector<std::uint8_t> on_demand;

  explicit TransferMatrix(int k = 0)
      : size(k), results(static_cast<std::size_t>(k) * k), solved(results.size(), 0), from_cache(results.size(), 0) {}
  // The sparse layout of `pairs` (any order, duplicates ignored), none solved yet.
  static TransferMatrix sparse(int k, std::vector<ConfigPair> pairs);

  bool is_sparse() const { return !row_start.empty(); }
  std::size_t slots() const { return results.size(); }
  // The slot of a → b, npos when the sparse layout does not hold the pair.
  std::size_t index(int a, int b) const;
  bool contains(int a, int b) const { return index(a, b) != npos; }
  // The pair of a slot.
  ConfigPair pair_of(std::size_t slot) const;
  const TransferResult& at(int a, int b) const { return results[index(a, b)]; }
  TransferResult& at(int a, int b) { return results[index(a, b)]; }
  // Sparse layout: adds the pairs not held yet (unsolved, marked on_demand), keeping every
  // result. Returns how many were new.
  std::size_t add_pairs(const std::vector<ConfigPair>& pairs);
};

struct MatrixStats {
  std::size_t total = 0;       // directed pairs between different points (sparse: held pairs)
  std::size_t solved = 0;      // solved by this run (mirrored directions count as solved)
  std::size_t from_cache = 0;  // taken from the cache
  std::size_t failed = 0;      // infeasible pairs among all
  std::size_t detours = 0;     // robot cell: pairs solved by a detour through a sampled stop
  std::size_t missing = 0;     // not available (interrupted run, or `sequence` on an incomplete cache)
  std::size_t on_demand = 0;   // sparse: pairs a tour needed outside the candidate set
};

}  // namespace robotour
