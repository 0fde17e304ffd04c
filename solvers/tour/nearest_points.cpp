// The nanoflann k-d tree behind NearestPoints.
#include "solvers/tour/nearest_points.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace robotour {

namespace {

// nanoflann's dataset interface over the stored points.
struct PointCloud {
  const std::vector<double>* coordinates;
  std::size_t dimension;
  std::size_t kdtree_get_point_count() const { return coordinates->size() / dimension; }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*coordinates)[i * dimension + dim]; }
  template <class Box> bool kdtree_get_bbox(Box&) const { return false; }  // let nanoflann compute it
};

// Leaves of this many points: nanoflann's default, a good balance for low-dimensional queries of
// k ≈ 10–30.
constexpr std::size_t kLeafSize = 10;

}  // namespace

struct NearestPoints::Tree {
  // Dimension −1: set at run time.
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud, double, std::uint32_t>,
                                                    PointCloud, -1, std::uint32_t>;
  PointCloud cloud;
  Index index;
  Tree(const std::vector<double>* coordinates, int dimension)
      : cloud{coordinates, static_cast<std::size_t>(dimension)},
        index(dimension, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize)) {}
};

NearestPoints::NearestPoints(std::vector<double> coordinates, int dimension)
    : coordinates_(std::move(coordinates)), dimension_(dimension) {
  if (dimension < 1 || coordinates_.size() % static_cast<std::size_t>(dimension) != 0)
    throw std::invalid_argument("NearestPoints: the coordinates are not whole points of the dimension");
  tree_ = std::make_unique<Tree>(&coordinates_, dimension_);
}

NearestPoints::~NearestPoints() = default;

void NearestPoints::nearest(const double* query, int k, std::vector<int>& out) const {
  out.clear();
  const std::size_t want = static_cast<std::size_t>(std::clamp(k, 0, size()));
  if (want == 0) return;
  std::vector<std::uint32_t> index(want);
  std::vector<double> dist2(want);
  const std::size_t found = tree_->index.knnSearch(query, want, index.data(), dist2.data());
  // nanoflann sorts by distance; equal distances are ordered by index so that the lists never
  // depend on the tree's internal layout.
  std::vector<std::pair<double, std::uint32_t>> hits(found);
  for (std::size_t i = 0; i < found; ++i) hits[i] = {dist2[i], index[i]};
  std::sort(hits.begin(), hits.end());
  for (const auto& [d, i] : hits) out.push_back(static_cast<int>(i));
}

std::vector<std::vector<int>> nearest_other_points(const NearestPoints& tree, int k) {
  const int n = tree.size();
  const int want = std::clamp(k, 0, std::max(n - 1, 0));
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(n));
  std::vector<int> hits;
  for (int i = 0; i < n; ++i) {
    tree.nearest(tree.point(i), want + 1, hits);
    for (int j : hits)
      if (j != i && static_cast<int>(lists[static_cast<std::size_t>(i)].size()) < want) lists[static_cast<std::size_t>(i)].push_back(j);
  }
  return lists;
}

}  // namespace robotour
