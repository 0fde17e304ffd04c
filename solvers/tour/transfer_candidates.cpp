// Candidate pools from k-d trees and the selection of candidate successors.
#include "solvers/tour/transfer_candidates.hpp"

#include <algorithm>
#include <stdexcept>

#include "solvers/tour/nearest_points.hpp"

namespace robotour {

namespace {
std::size_t u(int i) { return static_cast<std::size_t>(i); }
}  // namespace

std::size_t CandidatePool::pairs() const {
  std::size_t total = 0;
  for (const auto& row : nodes) total += row.size();
  return total;
}

CandidatePool candidate_pool(const NearestPoints& joint, const std::vector<int>& point_of,
                             const std::vector<Eigen::Vector3d>& points, const CandidateOptions& options) {
  const int n_configs = joint.size();
  if (point_of.size() != static_cast<std::size_t>(n_configs)) throw std::invalid_argument("candidate_pool: one point per configuration");
  if (options.successors < 1) throw std::invalid_argument("candidate_pool: need K ≥ 1 candidate successors");
  for (int p : point_of)
    if (p < 0 || p >= static_cast<int>(points.size())) throw std::invalid_argument("candidate_pool: point out of range");
  std::vector<std::vector<int>> configs_of(points.size());
  int most = 1;
  for (int c = 0; c < n_configs; ++c) {
    configs_of[u(point_of[u(c)])].push_back(c);
    most = std::max(most, static_cast<int>(configs_of[u(point_of[u(c)])].size()));
  }
  const std::vector<std::vector<int>> task = nearest_other_points(points, options.task_neighbours);
  CandidatePool pool;
  pool.nodes.resize(u(n_configs));
  pool.task_points.resize(u(n_configs));
  const int preselect = std::max(options.preselect, options.successors);
  std::vector<int> hits;
  for (int c = 0; c < n_configs; ++c) {
    // Configurations of c's own point may take up to `most` of the hits: ask for that many more.
    joint.nearest(joint.point(c), preselect + most, hits);
    std::vector<int>& row = pool.nodes[u(c)];
    for (int h : hits)
      if (point_of[u(h)] != point_of[u(c)] && static_cast<int>(row.size()) < preselect) row.push_back(h);
    pool.task_points[u(c)] = task[u(point_of[u(c)])];
    for (int p : pool.task_points[u(c)])
      for (int h : configs_of[u(p)]) row.push_back(h);
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
  }
  return pool;
}

std::vector<std::pair<int, int>> select_candidates(const CandidatePool& pool,
                                                   const std::vector<std::vector<double>>& estimates,
                                                   const std::vector<int>& point_of, const CandidateOptions& options) {
  if (estimates.size() != pool.nodes.size()) throw std::invalid_argument("select_candidates: one estimate row per configuration");
  std::vector<std::pair<int, int>> pairs;
  std::vector<std::pair<double, int>> ranked;
  for (std::size_t c = 0; c < pool.nodes.size(); ++c) {
    const std::vector<int>& row = pool.nodes[c];
    if (estimates[c].size() != row.size()) throw std::invalid_argument("select_candidates: one estimate per pooled pair");
    ranked.clear();
    for (std::size_t i = 0; i < row.size(); ++i) ranked.emplace_back(estimates[c][i], row[i]);
    std::sort(ranked.begin(), ranked.end());  // by estimate, ties by index: deterministic
    const int a = static_cast<int>(c);
    for (std::size_t i = 0; i < ranked.size() && static_cast<int>(i) < options.successors; ++i) {
      pairs.emplace_back(a, ranked[i].second);
      pairs.emplace_back(ranked[i].second, a);  // closed under reversal
    }
    for (int p : pool.task_points[c]) {
      const auto best = std::find_if(ranked.begin(), ranked.end(), [&](const auto& r) { return point_of[u(r.second)] == p; });
      if (best == ranked.end()) continue;
      pairs.emplace_back(a, best->second);
      pairs.emplace_back(best->second, a);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace robotour
