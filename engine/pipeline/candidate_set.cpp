#include "engine/pipeline/candidate_set.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "engine/pipeline/pair_batch.hpp"
#include "engine/pipeline/signals.hpp"
#include "solvers/tour/transfer_candidates.hpp"

namespace robotour {

namespace {
// Estimates per interrupt check and progress step: small enough that Ctrl-C answers at once.
constexpr std::size_t kEstimateBatch = 4096;
}  // namespace

TransferSettings estimate_settings(const TransferSettings& exact) {
  TransferSettings s = exact;
  s.optimize_path = false;
  s.grid = kEstimateGrid;
  s.check_factor = 1;  // the estimate only ranks pairs; the exact solve verifies on the fine grid
  return s;
}

std::size_t candidate_pairs_bound(std::size_t configs, int successors) {
  return 2 * configs * static_cast<std::size_t>(successors + kTaskNeighbours);
}

CandidateSet choose_candidates(const RobotModel& model, const CellModel& /*cell*/,
                               const TransferSettings& exact, const std::vector<Configuration>& configs,
                               const std::vector<Vec3>& points, int successors, ProgressMode progress_mode) {
  const auto start = std::chrono::steady_clock::now();
  CandidateOptions options;
  options.successors = successors;
  options.preselect = kPreselectPerCandidate * successors;
  options.task_neighbours = kTaskNeighbours;
  std::vector<JointVec> scaled;
  std::vector<int> point_of;
  for (const Configuration& c : configs) {
    scaled.push_back(c.q.cwiseQuotient(model.velocity_limits));  // distance ≈ seconds at full speed
    point_of.push_back(c.point);
  }
  const CandidatePool pool = candidate_pool(scaled, point_of, points, options);

  std::vector<PairQuery> queries;
  queries.reserve(pool.pairs());
  for (std::size_t a = 0; a < pool.nodes.size(); ++a)
    for (int b : pool.nodes[a]) queries.push_back({configs[a].q, configs[static_cast<std::size_t>(b)].q});
  CandidateSet out;
  out.estimated = queries.size();
  const TransferSettings settings = estimate_settings(exact);
  // Without the obstacles: on a work plane the straight joint line between two points on it
  // crosses the plane, so with them nearly every estimate is +inf and ranks nothing. The
  // straight line's time under the dynamics alone still orders pairs like the exact times.
  const CellModel no_obstacles;
  PairBatchSolver solver(model, no_obstacles, settings);
  std::vector<double> times(queries.size());
  {
    Progress progress("candidate estimates", queries.size(), progress_mode);
    std::vector<TransferResult> results;
    std::vector<std::uint8_t> done;
    for (std::size_t begin = 0; begin < queries.size(); begin += kEstimateBatch) {
      const std::size_t end = std::min(queries.size(), begin + kEstimateBatch);
      solver.solve(queries, begin, end, results, done, &progress);
      if (interrupt_requested()) {
        out.interrupted = true;
        return out;
      }
      for (std::size_t i = begin; i < end; ++i) times[i] = results[i - begin].time;
    }
  }
  std::vector<std::vector<double>> estimates(pool.nodes.size());
  std::size_t next = 0;
  for (std::size_t a = 0; a < pool.nodes.size(); ++a)
    for (std::size_t i = 0; i < pool.nodes[a].size(); ++i) estimates[a].push_back(times[next++]);
  out.pairs = select_candidates(pool, estimates, point_of, options);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("candidates: {} pairs priced by the estimate, {} candidate pairs kept ({:.1f} per configuration, K = {})",
               out.estimated, out.pairs.size(), static_cast<double>(out.pairs.size()) / configs.size(), successors);
  return out;
}

}  // namespace robotour
