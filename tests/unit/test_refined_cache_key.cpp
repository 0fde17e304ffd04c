// The cache keys of refined transfers (io/cache_key.hpp, make_refined_cache_context): apart from
// the matrix's key and from each other's by grid, and the matrix's key unchanged.
#include <gtest/gtest.h>

#include <string>

#include "io/cache_key.hpp"
#include "solvers/robot/presets.hpp"

using namespace robotour;

TEST(RefinedCacheKey, DiffersFromTheMatrixKeyAndByGrid) {
  const RobotModel model = make_elbow3();
  const CacheContext matrix = make_cache_context(model.name, model.fingerprint(), {}, TransferSettings{});
  const CacheContext r200 = make_refined_cache_context(matrix, 200), r300 = make_refined_cache_context(matrix, 300);
  const JointVec qa = Vec3(0.1, -0.4, 0.9), qb = Vec3(0.9, 0.3, -0.2);
  const CacheKey k = transfer_cache_key(matrix, qa, qb);
  EXPECT_FALSE(transfer_cache_key(r200, qa, qb) == k);
  EXPECT_FALSE(transfer_cache_key(r200, qa, qb) == transfer_cache_key(r300, qa, qb));
  EXPECT_TRUE(transfer_cache_key(make_refined_cache_context(matrix, 200), qa, qb) == transfer_cache_key(r200, qa, qb));
  EXPECT_NE(r200.fingerprint, matrix.fingerprint);
  EXPECT_NE(r200.description.find("refined on grid 200"), std::string::npos);
  // The matrix context itself is what it always was: refinement adds keys, it changes none.
  EXPECT_TRUE(transfer_cache_key(matrix, qa, qb) ==
              transfer_cache_key(model.fingerprint(), {}, TransferSettings{}, qa, qb));
}
