#pragma once
// The n² transfer results between configurations, plus where each came from.
#include <cstdint>
#include <vector>

#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

// One inverse-kinematics solution of one task point: a node of the (generalised) TSP.
struct Configuration {
  int point = 0;        // 0-based task point index (the cluster)
  std::string branch;   // IK branch name (front_up, ...)
  Vec3 q = Vec3::Zero();
};

struct TransferMatrix {
  int size = 0;                        // K configurations
  std::vector<TransferResult> results; // row-major K×K; pairs within one point are never used
  std::vector<std::uint8_t> solved;    // 1 where results holds a real result
  std::vector<std::uint8_t> from_cache;

  explicit TransferMatrix(int k = 0)
      : size(k), results(static_cast<std::size_t>(k) * k), solved(results.size(), 0), from_cache(results.size(), 0) {}
  std::size_t index(int a, int b) const { return static_cast<std::size_t>(a) * size + b; }
  const TransferResult& at(int a, int b) const { return results[index(a, b)]; }
  TransferResult& at(int a, int b) { return results[index(a, b)]; }
};

struct MatrixStats {
  std::size_t total = 0;       // directed pairs between different points
  std::size_t solved = 0;      // solved by this run (mirrored directions count as solved)
  std::size_t from_cache = 0;  // taken from the cache
  std::size_t failed = 0;      // infeasible pairs among all
  std::size_t missing = 0;     // not available (interrupted run, or `sequence` on an incomplete cache)
};

}  // namespace robotour
