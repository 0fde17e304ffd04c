#pragma once
// k nearest neighbours among 3-D points (task points, or configurations in scaled joint space)
// through a k-d tree (nanoflann): O(n log n) to build, O(k log n) per query, so candidate lists
// for 10,000 points never look at all n² pairs.
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace robotour {

class NearestPoints {
 public:
  explicit NearestPoints(std::vector<Eigen::Vector3d> points);
  ~NearestPoints();
  NearestPoints(const NearestPoints&) = delete;
  NearestPoints& operator=(const NearestPoints&) = delete;

  int size() const { return static_cast<int>(points_.size()); }
  // The (up to) k points nearest to `query` by Euclidean distance, nearest first.
  void nearest(const Eigen::Vector3d& query, int k, std::vector<int>& out) const;

 private:
  struct Tree;
  std::vector<Eigen::Vector3d> points_;
  std::unique_ptr<Tree> tree_;
};

// For every point, its k nearest other points, nearest first (k is capped at n − 1).
std::vector<std::vector<int>> nearest_other_points(const std::vector<Eigen::Vector3d>& points, int k);

}  // namespace robotour
