#include "engine/pipeline/sequencing.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "engine/pipeline/cluster.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/sparse_sequencing.hpp"
#include "solvers/tour/baseline_tours.hpp"
#include "solvers/tour/cluster_decoder.hpp"
#include "solvers/tour/tour_lower_bound.hpp"

namespace robotour {

namespace {

TourProblem config_problem(Eigen::MatrixXd cost, const std::vector<Configuration>& configs, const TourOptions& tour) {
  TourProblem p;
  p.cost = std::move(cost);
  p.cluster.reserve(configs.size());
  for (const Configuration& c : configs) p.cluster.push_back(c.point);
  p.closed = tour.closed;
  p.start_cluster = tour.start_point;
  return p;
}

// Times of the held pairs; +inf for infeasible ones and, in a sparse matrix, for pairs not held.
Eigen::MatrixXd time_matrix(const TransferMatrix& m, const std::vector<Configuration>& configs) {
  const int k = m.size;
  Eigen::MatrixXd t = Eigen::MatrixXd::Constant(k, k, std::numeric_limits<double>::infinity());
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      if (a == b) t(a, b) = 0.0;
      else if (configs[a].point != configs[b].point && m.contains(a, b) && m.solved[m.index(a, b)]) t(a, b) = m.at(a, b).time;
    }
  return t;
}

// The time problem with a pair not solved (the time matrix's +inf) at 0, a lower bound of any
// time: every pair of a finished dense matrix is solved, and then it is the time problem itself.
TourProblem dense_bound_problem(const TourProblem& time_problem, const TransferMatrix& m,
                                const std::vector<Configuration>& configs) {
  TourProblem p = time_problem;
  for (int a = 0; a < m.size; ++a)
    for (int b = 0; b < m.size; ++b)
      if (configs[a].point != configs[b].point && !(m.contains(a, b) && m.solved[m.index(a, b)])) p.cost(a, b) = 0.0;
  return p;
}

// True where the pair is known to be infeasible (solved, time +inf); unknown pairs are not.
bool known_infeasible(const TransferMatrix& m, int a, int b) {
  const std::size_t s = m.index(a, b);
  return s != TransferMatrix::npos && m.solved[s] && !is_feasible(m.results[s].status);
}

// Solves the pairs `nodes` needs outside the matrix and copies their times into `cost`.
// Returns whether any pair was added.
bool complete_tour_pairs(TransferMatrix& matrix, const std::vector<int>& nodes, bool closed,
                         const SolveOnDemand& solve_on_demand, Eigen::MatrixXd& cost) {
  const std::vector<ConfigPair> need = missing_tour_pairs(matrix, nodes, closed);
  if (need.empty() || !solve_on_demand) return false;
  solve_on_demand(matrix, need);
  for (const auto& [a, b] : need) cost(a, b) = matrix.at(a, b).time;
  return true;
}

}  // namespace

TourProblem time_tour_problem(const TransferMatrix& matrix, const std::vector<Configuration>& configs,
                              const TourOptions& tour) {
  return config_problem(time_matrix(matrix, configs), configs, tour);
}

BoundedGa bound_min_time(const TourProblem& bound_problem, const GaSettings& ga, const ExactCosts& exact) {
  const auto start = std::chrono::steady_clock::now();
  BoundedGa b;
  const PricedBound priced = priced_lower_bound(bound_problem, exact, ga.bound_rounds);
  b.bound = priced.bound;
  for (std::size_t r = 0; r < priced.values.size(); ++r) spdlog::debug("lower bound, round {}: {:.6g} s", r + 1, priced.values[r]);
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  b.ga = ga;
  b.ga.lower_bound = b.bound.value;
  spdlog::info("lower bound of min_time: {:.6g} s ({}, {} iterations, {:.1f} s{}{})", b.bound.value, b.bound.method,
               b.bound.iterations, b.seconds,
               priced.priced > 0 ? fmt::format("; {} rounds, {} pairs priced exactly{}", priced.rounds, priced.priced,
                                               priced.settled ? ", the last 1-tree on exact pairs only" : "")
                                 : std::string(),
               priced.branched_leaves > 0 ? fmt::format("; {} leaves split by configuration", priced.branched_leaves)
                                          : std::string());
  return b;
}

std::vector<ConfigPair> missing_tour_pairs(const TransferMatrix& matrix, const std::vector<int>& nodes, bool closed) {
  std::vector<ConfigPair> need;
  const std::size_t n = nodes.size();
  const std::size_t transfers = closed ? n : (n ? n - 1 : 0);
  for (std::size_t i = 0; i < transfers; ++i) {
    const int a = nodes[i], b = nodes[(i + 1) % n];
    if (a != b && !matrix.contains(a, b)) need.emplace_back(a, b);
  }
  return need;
}

MethodTour evaluate_tour(const std::string& method, const std::vector<int>& order, const std::vector<int>& configs,
                         const TransferMatrix& matrix, bool closed) {
  MethodTour t;
  t.method = method;
  t.order = order;
  t.configs = configs;
  const std::size_t n = configs.size();
  const std::size_t transfers = closed ? n : (n ? n - 1 : 0);
  for (std::size_t i = 0; i < transfers; ++i) {
    const std::size_t slot = matrix.index(configs[i], configs[(i + 1) % n]);
    static const TransferResult unknown;  // a pair a sparse matrix does not hold: time +inf
    const TransferResult& r = slot == TransferMatrix::npos ? unknown : matrix.results[slot];
    t.transfer_times.push_back(r.time);
    t.transfer_lengths.push_back(r.path_length);
    t.total_time += r.time;
    t.path_length += r.path_length;
    t.angular_travel += r.angular_travel;
  }
  return t;
}

SequencingOutcome sequence_tours(const std::vector<Vec3>& points, const std::vector<Configuration>& configs,
                                 TransferMatrix& matrix, const TourOptions& tour, const GaSettings& ga,
                                 int threads, const SolveOnDemand& solve_on_demand) {
  if (matrix.is_sparse() && sparse_plain_applies(configs, tour, matrix))
    return sequence_sparse_plain(points, configs, matrix, tour, ga, solve_on_demand);
  if (matrix.is_sparse()) return sequence_sparse_clustered(points, configs, matrix, tour, ga, solve_on_demand);
  const auto start = std::chrono::steady_clock::now();
  SequencingOutcome out;
  std::vector<JointVec> qs;
  for (const Configuration& c : configs) qs.push_back(c.q);
  TourProblem time_problem = time_tour_problem(matrix, configs, tour);
  // The angular-travel baseline only uses transfers that exist: an infeasible pair is forbidden
  // for it too, so a baseline is never "better" by way of a motion the robot cannot make. (A
  // sparse matrix's unsolved pairs are not known to be infeasible: the baseline may use them.)
  Eigen::MatrixXd angle = angular_travel_matrix(qs);
  for (int a = 0; a < angle.rows(); ++a)
    for (int b = 0; b < angle.cols(); ++b)
      if (a != b && (configs[a].point == configs[b].point || known_infeasible(matrix, a, b)))
        angle(a, b) = std::numeric_limits<double>::infinity();
  const TourProblem angle_problem = config_problem(std::move(angle), configs, tour);

  // Baseline 1: shortest tour through the task points; its configurations are those with the
  // least joint travel for that order (what a planner without a dynamics model would choose).
  TourProblem distance_problem;
  distance_problem.cost = euclidean_matrix(points);
  distance_problem.closed = tour.closed;
  distance_problem.start_cluster = tour.start_point;
  const GaResult by_distance = solve_tour_on_cluster(distance_problem, ga, {}, threads);
  const Tour distance_tour = decode_nodes(angle_problem, by_distance.best.order);
  // Baseline 2: least total joint travel Σ|Δq| over configurations.
  const GaResult by_angle = solve_tour_on_cluster(angle_problem, ga, {}, threads);
  // Sparse: the baselines are timed on exact transfers too.
  complete_tour_pairs(matrix, distance_tour.nodes, tour.closed, solve_on_demand, time_problem.cost);
  complete_tour_pairs(matrix, by_angle.best.nodes, tour.closed, solve_on_demand, time_problem.cost);

  std::vector<Tour> seeds;
  for (const Tour* t : {&distance_tour, &by_angle.best}) {
    Tour s = *t;
    s.cost = tour_cost(time_problem, s.nodes);
    seeds.push_back(std::move(s));
  }
  const BoundedGa bounded = bound_min_time(dense_bound_problem(time_problem, matrix, configs), ga);
  out.ga = solve_tour_on_cluster(time_problem, bounded.ga, seeds, threads);
  for (int round = 0; round < kOnDemandRounds &&
                      complete_tour_pairs(matrix, out.ga.best.nodes, tour.closed, solve_on_demand, time_problem.cost);
       ++round) {
    Tour best = out.ga.best;
    best.cost = tour_cost(time_problem, best.nodes);
    seeds.push_back(std::move(best));
    out.ga = solve_tour_on_cluster(time_problem, bounded.ga, seeds, threads);
  }
  if (!std::isfinite(out.ga.best.cost))
    throw InfeasibleError("no tour with finite motion time exists: some task points cannot be connected "
                          "(see the infeasible pairs with `robotour inspect`)");
  out.min_time = evaluate_tour("min_time", out.ga.best.order, out.ga.best.nodes, matrix, tour.closed);
  out.min_distance = evaluate_tour("min_distance", distance_tour.order, distance_tour.nodes, matrix, tour.closed);
  out.min_angle = evaluate_tour("min_angle", by_angle.best.order, by_angle.best.nodes, matrix, tour.closed);
  out.gap = make_tour_gap(out.min_time.total_time, bounded.bound, bounded.bound.value);  // every pair is held
  out.bound_seconds = bounded.seconds;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("sequencing: min_time {:.4f} s, min_distance {:.4f} s, min_angle {:.4f} s ({} generations, {})",
               out.min_time.total_time, out.min_distance.total_time, out.min_angle.total_time, out.ga.generations,
               out.ga.stop_reason);
  return out;
}

}  // namespace robotour
