#include "solvers/transfer/transfer_types.hpp"

#include <iterator>
#include <stdexcept>

namespace robotour {

const char* to_string(TransferStatus s) {
  switch (s) {
    case TransferStatus::optimal: return "optimal";
    case TransferStatus::straight: return "straight";
    case TransferStatus::fallback: return "fallback";
    case TransferStatus::infeasible: return "infeasible";
    case TransferStatus::degenerate: return "degenerate";
  }
  return "unknown";
}

TransferStatus transfer_status_from_string(const std::string& s) {
  for (TransferStatus t : {TransferStatus::optimal, TransferStatus::straight, TransferStatus::fallback,
                           TransferStatus::infeasible, TransferStatus::degenerate})
    if (s == to_string(t)) return t;
  throw std::invalid_argument("unknown transfer status '" + s + "'");
}

const char* to_string(PathOptimizer o) {
  switch (o) {
    case PathOptimizer::slsqp: return "slsqp";
  }
  return "unknown";
}

PathOptimizer path_optimizer_from_string(const std::string& s) {
  std::string names;  // "a, b, ... or z"
  const std::size_t n = std::size(kPathOptimizers);
  for (std::size_t i = 0; i < n; ++i) {
    if (s == to_string(kPathOptimizers[i])) return kPathOptimizers[i];
    names += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + to_string(kPathOptimizers[i]);
  }
  // An older job file may name an optimiser that was measured and dropped: say why it is refused.
  throw std::invalid_argument("unknown path optimizer '" + s + "' (expected " + names +
                              "; the optimisers measured against it are not offered, docs/path_optimisers.md)");
}

}  // namespace robotour
