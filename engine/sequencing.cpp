#include "engine/sequencing.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "engine/cluster.hpp"
#include "engine/commands.hpp"
#include "solvers/tour/baseline_tours.hpp"
#include "solvers/tour/cluster_decoder.hpp"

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

Eigen::MatrixXd time_matrix(const TransferMatrix& m, const std::vector<Configuration>& configs) {
  const int k = m.size;
  Eigen::MatrixXd t = Eigen::MatrixXd::Constant(k, k, std::numeric_limits<double>::infinity());
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      if (a == b) t(a, b) = 0.0;
      else if (configs[a].point != configs[b].point && m.solved[m.index(a, b)]) t(a, b) = m.at(a, b).time;
    }
  return t;
}

}  // namespace

MethodTour evaluate_tour(const std::string& method, const std::vector<int>& order, const std::vector<int>& configs,
                         const TransferMatrix& matrix, bool closed) {
  MethodTour t;
  t.method = method;
  t.order = order;
  t.configs = configs;
  const std::size_t n = configs.size();
  const std::size_t transfers = closed ? n : (n ? n - 1 : 0);
  for (std::size_t i = 0; i < transfers; ++i) {
    const TransferResult& r = matrix.at(configs[i], configs[(i + 1) % n]);
    t.transfer_times.push_back(r.time);
    t.transfer_lengths.push_back(r.path_length);
    t.total_time += r.time;
    t.path_length += r.path_length;
    t.angular_travel += r.angular_travel;
  }
  return t;
}

SequencingOutcome sequence_tours(const std::vector<Vec3>& points, const std::vector<Configuration>& configs,
                                 const TransferMatrix& matrix, const TourOptions& tour, const GaSettings& ga,
                                 int threads) {
  const auto start = std::chrono::steady_clock::now();
  SequencingOutcome out;
  std::vector<Vec3> qs;
  for (const Configuration& c : configs) qs.push_back(c.q);
  const TourProblem time_problem = config_problem(time_matrix(matrix, configs), configs, tour);
  // The angular-travel baseline only uses transfers that exist: an infeasible pair is forbidden
  // for it too, so a baseline is never "better" by way of a motion the robot cannot make.
  Eigen::MatrixXd angle = angular_travel_matrix(qs);
  for (int a = 0; a < angle.rows(); ++a)
    for (int b = 0; b < angle.cols(); ++b)
      if (!std::isfinite(time_problem.cost(a, b))) angle(a, b) = std::numeric_limits<double>::infinity();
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

  std::vector<Tour> seeds;
  for (const Tour* t : {&distance_tour, &by_angle.best}) {
    Tour s = *t;
    s.cost = tour_cost(time_problem, s.nodes);
    seeds.push_back(std::move(s));
  }
  out.ga = solve_tour_on_cluster(time_problem, ga, seeds, threads);
  if (!std::isfinite(out.ga.best.cost))
    throw InfeasibleError("no tour with finite motion time exists: some task points cannot be connected "
                          "(see the infeasible pairs with `robotour inspect`)");
  out.min_time = evaluate_tour("min_time", out.ga.best.order, out.ga.best.nodes, matrix, tour.closed);
  out.min_distance = evaluate_tour("min_distance", distance_tour.order, distance_tour.nodes, matrix, tour.closed);
  out.min_angle = evaluate_tour("min_angle", by_angle.best.order, by_angle.best.nodes, matrix, tour.closed);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("sequencing: min_time {:.4f} s, min_distance {:.4f} s, min_angle {:.4f} s ({} generations, {})",
               out.min_time.total_time, out.min_distance.total_time, out.min_angle.total_time, out.ga.generations,
               out.ga.stop_reason);
  return out;
}

}  // namespace robotour
