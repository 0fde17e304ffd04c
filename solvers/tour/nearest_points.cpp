// The nanoflann k-d tree behind NearestPoints.
#include "solvers/tour/nearest_points.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cstdint>

namespace robotour {

namespace {

// nanoflann's dataset interface over the stored points.
struct PointCloud {
  const std::vector<Eigen::Vector3d>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][static_cast<Eigen::Index>(dim)]; }
  template <class Box> bool kdtree_get_bbox(Box&) const { return false; }  // let nanoflann compute it
};

// Leaves of this many points: nanoflann's default, a good balance for 3-D queries of k ≈ 10–30.
constexpr std::size_t kLeafSize = 10;

}  // namespace

struct NearestPoints::Tree {
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud, double, std::uint32_t>,
                                                    PointCloud, 3, std::uint32_t>;
  PointCloud cloud;
  Index index;
  explicit Tree(const std::vector<Eigen::Vector3d>* points)
      : cloud{points}, index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize)) {}
};

NearestPoints::NearestPoints(std::vector<Eigen::Vector3d> points)
    : points_(std::move(points)), tree_(std::make_unique<Tree>(&points_)) {}

NearestPoints::~NearestPoints() = default;

void NearestPoints::nearest(const Eigen::Vector3d& query, int k, std::vector<int>& out) const {
  out.clear();
  const std::size_t want = static_cast<std::size_t>(std::clamp(k, 0, size()));
  if (want == 0) return;
  std::vector<std::uint32_t> index(want);
  std::vector<double> dist2(want);
  const std::size_t found = tree_->index.knnSearch(query.data(), want, index.data(), dist2.data());
  // nanoflann sorts by distance; equal distances are ordered by index so that the lists never
  // depend on the tree's internal layout.
  std::vector<std::pair<double, std::uint32_t>> hits(found);
  for (std::size_t i = 0; i < found; ++i) hits[i] = {dist2[i], index[i]};
  std::sort(hits.begin(), hits.end());
  for (const auto& [d, i] : hits) out.push_back(static_cast<int>(i));
}

std::vector<std::vector<int>> nearest_other_points(const std::vector<Eigen::Vector3d>& points, int k) {
  const NearestPoints tree(points);
  const int n = static_cast<int>(points.size());
  const int want = std::clamp(k, 0, std::max(n - 1, 0));
  std::vector<std::vector<int>> lists(points.size());
  std::vector<int> hits;
  for (int i = 0; i < n; ++i) {
    tree.nearest(points[static_cast<std::size_t>(i)], want + 1, hits);
    for (int j : hits)
      if (j != i && static_cast<int>(lists[static_cast<std::size_t>(i)].size()) < want) lists[static_cast<std::size_t>(i)].push_back(j);
  }
  return lists;
}

}  // namespace robotour
