#pragma once
// Content address of one transfer result (docs/cache.md): a 128-bit XXH3 hash of a canonical byte
// string of everything that can change the result — the robot fingerprint (geometry, inertia,
// bounds, friction, payload), the obstacles, every TransferSettings field, the solver version and
// the pair qa → qb as exact doubles. Jobs that share pairs therefore share cache records.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "solvers/collision/cell.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/collision/cell_model.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

struct CacheKey {
  std::uint64_t hi = 0, lo = 0;

  std::string to_hex() const;  // 32 lower-case hex digits, hi first
  // nullopt unless `hex` is exactly 32 hex digits.
  static std::optional<CacheKey> from_hex(const std::string& hex);
  friend bool operator==(const CacheKey&, const CacheKey&) = default;
};

struct CacheKeyHash {
  std::size_t operator()(const CacheKey& k) const noexcept {
    return static_cast<std::size_t>(k.lo ^ (k.hi * 0x9E3779B97F4A7C15ull));
  }
};

// The part of a key shared by every pair of one job (robot, obstacles, settings, solver version),
// hashed once. `fingerprint` (64-bit) tells which robot/settings a cache record was made with,
// and `description` is the human label `robotour inspect` shows for it.
struct CacheContext {
  std::string canonical;  // canonical bytes of the shared part
  std::uint64_t fingerprint = 0;
  std::string description;
};

CacheContext make_cache_context(const std::string& robot_name, const std::string& robot_fingerprint,
                                const std::vector<PlaneObstacle>& obstacles,
                                     const TransferSettings& settings);

// Everything of the cell beyond its planes that can change a transfer: each solid obstacle's shape
// (a mesh by its vertex and triangle data exactly, not its file name) and world pose, each link
// shape's link, body, shape and pose, the clearance, the self-collision flag and the allowed pairs
// (order-free). Reals as hex floats (−0 as +0), so equal cells give equal text on any host.
std::string cell_fingerprint(const Cell& cell);
// The context of a job with a robot cell: the planes as above and, only when the cell checks
// collision, its cell_fingerprint and the link pairs its allowed-collision matrix left, so that a
// job without solids or collision settings keeps its keys.
CacheContext make_cell_cache_context(const std::string& robot_name, const std::string& robot_fingerprint,
                                     const CellModel& cell, const TransferSettings& settings);

// The context of the refined transfers of a job (docs/tour_refinement.md): the job's own context
// (make_cell_cache_context), the refine grid and, when the richer path is tried, its interior knots
// (transfer.refine_knots), so a refined record never shares a key with the matrix record it
// refines, nor with one refined on another grid or with another path family.
CacheContext make_refined_cache_context(const CacheContext& matrix_context, int refine_grid, int refine_knots = 0);

CacheKey transfer_cache_key(const CacheContext& context, const JointVec& qa, const JointVec& qb);
CacheKey transfer_cache_key(const std::string& robot_fingerprint, const std::vector<PlaneObstacle>& obstacles,
                            const TransferSettings& settings, const JointVec& qa, const JointVec& qb);

}  // namespace robotour

template <>
struct std::hash<robotour::CacheKey> : robotour::CacheKeyHash {};
