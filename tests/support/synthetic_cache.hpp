#pragma once
// Cache records whose every field is a function of (batch, index): the transfer cache's and
// `robotour inspect`'s tests write them and check each one back intact.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "io/cache_key.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour::test_support {

// A result whose every field is a function of (batch, index), so a record can be checked intact.
inline TransferResult synthetic_result(std::uint64_t batch, std::uint64_t index) {
  TransferResult r;
  const double b = static_cast<double>(batch), i = static_cast<double>(index);
  r.time = 1.0 + b + i * 1e-3;
  r.straight_time = r.time * 1.05;
  r.slopes.resize(6);  // a 3-joint arm
  for (int k = 0; k < 6; ++k) r.slopes[k] = b - i + 0.1 * k;
  r.status = static_cast<TransferStatus>((batch + index) % 5);
  if (r.status == TransferStatus::infeasible) r.time = std::numeric_limits<double>::infinity();
  r.iterations = static_cast<int>(index * 3);
  r.evaluations = static_cast<int>(batch * 7 + index);
  r.solve_seconds = 1e-4 * i;
  r.path_length = 0.5 + i;
  r.angular_travel = 2.0 + b;
  r.alpha = 1.0 + 1e-3 * i;
  r.max_torque_ratio = 0.99;
  r.max_velocity_ratio = 0.5;
  r.message = r.status == TransferStatus::optimal
                  ? ""
                  : "batch " + std::to_string(batch) + " item " + std::to_string(index);
  return r;
}

inline std::vector<std::pair<CacheKey, TransferResult>> synthetic_batch(std::uint64_t batch, std::uint64_t size) {
  std::vector<std::pair<CacheKey, TransferResult>> out;
  for (std::uint64_t i = 0; i < size; ++i) out.emplace_back(CacheKey{batch, i}, synthetic_result(batch, i));
  return out;
}

}  // namespace robotour::test_support
