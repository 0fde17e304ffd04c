// Uniform-grid nearest-neighbour queries: O(n) build, expected O(k) per query on spread points.
#include "solvers/tour/candidates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace robotour {

namespace {
// About this many points per cell: few enough to scan, enough that a query touches few cells.
constexpr double kPointsPerCell = 2.0;
std::size_t u(int i) { return static_cast<std::size_t>(i); }
}  // namespace

PointGrid::PointGrid(const std::vector<double>& x, const std::vector<double>& y) : x_(x), y_(y) {
  const int n = static_cast<int>(x.size());
  if (y.size() != x.size()) throw std::invalid_argument("PointGrid: x and y differ in length");
  if (n == 0) return;
  const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  const auto [ymin, ymax] = std::minmax_element(y.begin(), y.end());
  x0_ = *xmin, y0_ = *ymin;
  const double w = std::max(*xmax - *xmin, 1e-12), h = std::max(*ymax - *ymin, 1e-12);
  size_ = std::sqrt(w * h * kPointsPerCell / n);
  if (!(size_ > 0.0) || !std::isfinite(size_)) size_ = std::max(w, h);
  // Degenerate (collinear) sets: keep the cell count linear in n.
  size_ = std::max(size_, std::max(w, h) / n);
  nx_ = std::min(n, static_cast<int>(w / size_) + 1);
  ny_ = std::min(n, static_cast<int>(h / size_) + 1);
  const std::size_t cells = u(nx_) * u(ny_);
  count_.assign(cells, 0);
  std::vector<int> cell_of(u(n));
  for (int i = 0; i < n; ++i) {
    cell_of[u(i)] = cell_y(y[u(i)]) * nx_ + cell_x(x[u(i)]);
    ++count_[u(cell_of[u(i)])];
  }
  start_.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] = start_[c] + count_[c];
  points_.resize(u(n));
  slot_.resize(u(n));
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int i = 0; i < n; ++i) {
    const int s = fill[u(cell_of[u(i)])]++;
    points_[u(s)] = i;
    slot_[u(i)] = s;
  }
}

int PointGrid::cell_x(double x) const { return std::clamp(static_cast<int>((x - x0_) / size_), 0, nx_ - 1); }
int PointGrid::cell_y(double y) const { return std::clamp(static_cast<int>((y - y0_) / size_), 0, ny_ - 1); }

double PointGrid::d2(int i, int j) const {
  const double dx = x_[u(i)] - x_[u(j)], dy = y_[u(i)] - y_[u(j)];
  return dx * dx + dy * dy;
}

// Any point outside the (2r+1)² block of cells around (cx, cy) is at least this far from point i
// (the distance to the block's border, measured from i's own position inside its cell).
double PointGrid::ring_bound2(int i, int cx, int cy, int r) const {
  const double px = x_[u(i)] - x0_, py = y_[u(i)] - y0_;
  double b = std::numeric_limits<double>::infinity();
  if (cx - r > 0) b = std::min(b, px - (cx - r) * size_);
  if (cx + r < nx_ - 1) b = std::min(b, (cx + r + 1) * size_ - px);
  if (cy - r > 0) b = std::min(b, py - (cy - r) * size_);
  if (cy + r < ny_ - 1) b = std::min(b, (cy + r + 1) * size_ - py);
  b = std::max(b, 0.0);
  return b * b;
}

template <class Visit> void PointGrid::visit_ring(int cx, int cy, int r, Visit&& visit) const {
  const auto cell = [&](int gx, int gy) {
    if (gx < 0 || gy < 0 || gx >= nx_ || gy >= ny_) return;
    const std::size_t c = u(gy) * u(nx_) + u(gx);
    for (int s = start_[c]; s < start_[c] + count_[c]; ++s) visit(points_[u(s)]);
  };
  if (r == 0) return cell(cx, cy);
  for (int gx = cx - r; gx <= cx + r; ++gx) cell(gx, cy - r), cell(gx, cy + r);
  for (int gy = cy - r + 1; gy <= cy + r - 1; ++gy) cell(cx - r, gy), cell(cx + r, gy);
}

void PointGrid::nearest(int i, int k, std::vector<int>& out) const {
  out.clear();
  const int cx = cell_x(x_[u(i)]), cy = cell_y(y_[u(i)]);
  const int max_r = std::max(nx_, ny_);
  // Max-heap of the k best (squared distance, index) so far.
  std::vector<std::pair<double, int>> heap;
  for (int r = 0; r <= max_r; ++r) {
    visit_ring(cx, cy, r, [&](int j) {
      if (j == i) return;
      const std::pair<double, int> cand{d2(i, j), j};
      if (static_cast<int>(heap.size()) < k) {
        heap.push_back(cand);
        std::push_heap(heap.begin(), heap.end());
      } else if (cand < heap.front()) {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = cand;
        std::push_heap(heap.begin(), heap.end());
      }
    });
    if (static_cast<int>(heap.size()) == k && ring_bound2(i, cx, cy, r) > heap.front().first) break;
  }
  std::sort_heap(heap.begin(), heap.end());
  for (const auto& [dist2, j] : heap) out.push_back(j);
}

int PointGrid::nearest_remaining(int i) const {
  const int cx = cell_x(x_[u(i)]), cy = cell_y(y_[u(i)]);
  const int max_r = std::max(nx_, ny_);
  std::pair<double, int> best{std::numeric_limits<double>::infinity(), -1};
  for (int r = 0; r <= max_r; ++r) {
    visit_ring(cx, cy, r, [&](int j) {
      if (j == i) return;
      const std::pair<double, int> cand{d2(i, j), j};
      if (cand < best) best = cand;
    });
    if (best.second >= 0 && ring_bound2(i, cx, cy, r) > best.first) break;
  }
  return best.second;
}

void PointGrid::remove(int i) {
  const std::size_t c = u(cell_y(y_[u(i)])) * u(nx_) + u(cell_x(x_[u(i)]));
  const int last = start_[c] + count_[c] - 1;
  const int s = slot_[u(i)];
  if (s > last) return;  // already removed
  const int other = points_[u(last)];
  std::swap(points_[u(s)], points_[u(last)]);
  slot_[u(other)] = s;
  slot_[u(i)] = last;
  --count_[c];
}

void PointGrid::restore_all() {
  for (std::size_t c = 0; c + 1 < start_.size(); ++c) count_[c] = start_[c + 1] - start_[c];
}

std::vector<int> nearest_neighbour_lists(const std::vector<double>& x, const std::vector<double>& y, int k) {
  const int n = static_cast<int>(x.size());
  if (k < 0 || k >= std::max(n, 1)) throw std::invalid_argument("nearest_neighbour_lists: need 0 ≤ k < n");
  const PointGrid grid(x, y);
  std::vector<int> lists(u(n) * u(k));
  std::vector<int> row;
  for (int i = 0; i < n; ++i) {
    grid.nearest(i, k, row);
    std::copy(row.begin(), row.end(), lists.begin() + static_cast<std::ptrdiff_t>(i) * k);
  }
  return lists;
}

}  // namespace robotour
