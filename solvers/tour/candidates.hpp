#pragma once
// Candidate neighbour lists for large planar instances without an n² matrix: a uniform grid over
// the points answers "the K nearest points of i" and "the nearest point not yet used" by searching
// rings of cells outwards until no unsearched cell can hold a closer point.
#include <vector>

namespace robotour {

class PointGrid {
 public:
  PointGrid(const std::vector<double>& x, const std::vector<double>& y);
  // The k nearest other points of point i by Euclidean distance, nearest first (ties by index).
  void nearest(int i, int k, std::vector<int>& out) const;
  // Nearest point to point i among those not removed (−1 when all are); i itself is never returned.
  int nearest_remaining(int i) const;
  void remove(int i);    // takes point i out of nearest_remaining's set
  void restore_all();    // puts every point back

 private:
  int cell_x(double x) const;
  int cell_y(double y) const;
  double d2(int i, int j) const;
  // Squared distance from point i to the nearest point of cells outside ring r around (cx, cy).
  double ring_bound2(int i, int cx, int cy, int r) const;
  template <class Visit> void visit_ring(int cx, int cy, int r, Visit&& visit) const;

  const std::vector<double>& x_;
  const std::vector<double>& y_;
  double x0_ = 0, y0_ = 0, size_ = 1;  // grid origin and cell edge
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, points_;    // CSR: points of cell c are points_[start_[c] .. start_[c]+count_[c])
  std::vector<int> count_, slot_;      // live points per cell; slot_[i] = index of i in points_
};

// n × k row-major lists of the k nearest points of every point (k < n).
std::vector<int> nearest_neighbour_lists(const std::vector<double>& x, const std::vector<double>& y, int k);

}  // namespace robotour
