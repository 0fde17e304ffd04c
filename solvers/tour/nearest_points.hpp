#pragma once
// k nearest neighbours among points of any dimension (task points in 3-D, or configurations in
// scaled joint space, one coordinate per joint) through a k-d tree (nanoflann): O(n log n) to
// build, O(k log n) per query, so candidate lists for 10,000 points never look at all n² pairs.
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace robotour {

class NearestPoints {
 public:
  // n points of `dimension` coordinates each, stored point after point.
  NearestPoints(std::vector<double> coordinates, int dimension);
  // Points given as Eigen column vectors of one size (Vector3d, a joint vector, ...).
  template <class Point>
  explicit NearestPoints(const std::vector<Point>& points) : NearestPoints(flatten(points), dimension_of(points)) {}
  ~NearestPoints();
  NearestPoints(const NearestPoints&) = delete;
  NearestPoints& operator=(const NearestPoints&) = delete;

  int size() const { return static_cast<int>(coordinates_.size() / static_cast<std::size_t>(dimension_)); }
  int dimension() const { return dimension_; }
  // The (up to) k points nearest to `query` (dimension() coordinates) by Euclidean distance,
  // nearest first.
  void nearest(const double* query, int k, std::vector<int>& out) const;
  template <class Point>
  void nearest(const Point& query, int k, std::vector<int>& out) const {
    nearest(query.data(), k, out);
  }
  const double* point(int i) const { return coordinates_.data() + static_cast<std::size_t>(i) * dimension_; }

 private:
  template <class Point>
  static int dimension_of(const std::vector<Point>& points) {
    return points.empty() ? 1 : static_cast<int>(points.front().size());
  }
  template <class Point>
  static std::vector<double> flatten(const std::vector<Point>& points) {
    std::vector<double> out;
    for (const Point& p : points) out.insert(out.end(), p.data(), p.data() + p.size());
    return out;
  }

  struct Tree;
  std::vector<double> coordinates_;
  int dimension_;
  std::unique_ptr<Tree> tree_;
};

// For every point of the tree, its k nearest other points, nearest first (k is capped at n − 1).
std::vector<std::vector<int>> nearest_other_points(const NearestPoints& tree, int k);
template <class Point>
std::vector<std::vector<int>> nearest_other_points(const std::vector<Point>& points, int k) {
  return nearest_other_points(NearestPoints(points), k);
}

}  // namespace robotour
