#include "engine/pipeline/sparse_sequencing.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "engine/pipeline/run_outcome.hpp"
#include "solvers/tour/cluster_decoder.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/nearest_points.hpp"
#include "solvers/tour/tour_gap.hpp"

namespace robotour {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Neighbour-list length of the two baselines' forms: 10 is what the planar `robotour tsp` uses
// (SymmetricTspOptions) and keeps EAX within 0.1 % of the optimum there.
constexpr int kBaselineNeighbours = 10;
// Neighbour-list length of the time form: a closed-under-reversal candidate set holds ~2K
// successors per node (15.6 at K = 8 on the plane tasks); 12 lets 2-opt, Or-opt and EAX's
// reconnection see nearly all of them.
constexpr int kTimeNeighbours = 12;

std::size_t u(int i) { return static_cast<std::size_t>(i); }

// Seconds between the GA's progress lines: long runs (thousands of points) stay visible without
// flooding the log.
constexpr double kGaProgressInterval = 5.0;

// The GA settings with a progress line per kGaProgressInterval: generation, best, elapsed and
// the time limit's bound on what is left (the GA may stop earlier, by stall or generations).
GaSettings with_progress(const GaSettings& ga, const char* label) {
  GaSettings s = ga;
  auto last = std::make_shared<double>(-kGaProgressInterval);
  s.on_epoch = [label, last, limit = ga.time_limit, generations = ga.generations, bound = ga.lower_bound](
                   int g, double seconds, double best) {
    if (seconds - *last < kGaProgressInterval) return;
    *last = seconds;
    const double gap = relative_gap(best, bound);
    spdlog::info("{}: generation {}/{}, best {:.4f}{}, {:.0f} s elapsed, ETA at most {:.0f} s (time limit)", label, g,
                 generations, best, std::isnan(gap) ? std::string() : fmt::format(" (gap {:.3f} %)", 100.0 * gap),
                 seconds, std::max(0.0, limit - seconds));
  };
  return s;
}

std::vector<int> flatten(const std::vector<std::vector<int>>& rows, int k) {
  std::vector<int> flat;
  flat.reserve(rows.size() * u(k));
  for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.begin() + k);
  return flat;
}

// The GA's closed city tour from city 0, listed from the fixed start (or city 0).
std::vector<int> canonical(std::vector<int> order, const TourOptions& tour) {
  const int first = tour.start_point >= 0 ? tour.start_point : 0;
  std::rotate(order.begin(), std::find(order.begin(), order.end(), first), order.end());
  return order;
}

// The bound problem of min_time on the sparse matrix (defined with its pieces below).
TourProblem min_time_bound_problem(const TransferMatrix& m, const std::vector<Configuration>& configs,
                                   const TourOptions& tour);
double candidate_bound(const TransferMatrix& m, const std::vector<Configuration>& configs, const TourOptions& tour);

// The time form of the held pairs: costs from the matrix (+inf: forbidden), unlisted pairs the
// penalty, each node's neighbours its kTimeNeighbours fastest held successors.
SymmetricTsp time_form(const TransferMatrix& m) {
  const int n = m.size;
  std::vector<SparseEdge> edges;
  double largest = 0.0;
  for (int a = 0; a < n; ++a) {
    const std::size_t first = m.row_start[u(a)], last = m.row_start[u(a) + 1];
    for (std::size_t s = first; s < last; ++s) {
      const double t = m.results[s].time;
      if (std::isfinite(t)) largest = std::max(largest, t);
      if (a < m.column[s]) edges.push_back({a, m.column[s], t});
    }
  }
  const int k = std::min(kTimeNeighbours, n - 1);
  std::vector<int> neighbours;
  neighbours.reserve(u(n) * u(k));
  std::vector<std::pair<double, int>> row;
  for (int a = 0; a < n; ++a) {
    row.clear();
    for (std::size_t s = m.row_start[u(a)]; s < m.row_start[u(a) + 1]; ++s) row.emplace_back(m.results[s].time, m.column[s]);
    std::sort(row.begin(), row.end());
    for (int t = 0; t < k && t < static_cast<int>(row.size()); ++t) neighbours.push_back(row[u(t)].second);
    // A row of fewer than k held pairs is padded with unheld nodes: they cost the penalty, the
    // largest cost there is, so the list stays sorted by cost.
    for (int c = (a + 1) % n; static_cast<int>(row.size()) < k; c = (c + 1) % n)
      if (c != a && std::none_of(row.begin(), row.end(), [c](const auto& r) { return r.second == c; })) {
        row.emplace_back(kInf, c);
        neighbours.push_back(c);
      }
  }
  return make_sparse_symmetric_tsp(n, edges, std::move(neighbours), k, {}, largest);
}

}  // namespace

bool sparse_plain_applies(const std::vector<Configuration>& configs, const TourOptions& tour, const TransferMatrix& m) {
  if (!tour.closed || configs.size() < 3 || !m.is_sparse()) return false;
  for (std::size_t c = 0; c < configs.size(); ++c)
    if (configs[c].point != static_cast<int>(c)) return false;
  for (std::size_t s = 0; s < m.slots(); ++s) {
    const auto [a, b] = m.pair_of(s);
    const std::size_t back = m.index(b, a);
    if (!m.solved[s] || back == TransferMatrix::npos || !m.solved[back]) return false;
    const double t = m.results[s].time, tb = m.results[back].time;
    if (!(t == tb || (!std::isfinite(t) && !std::isfinite(tb)))) return false;
  }
  return true;
}

SequencingOutcome sequence_sparse_plain(const std::vector<Vec3>& points, const std::vector<Configuration>& configs,
                                        TransferMatrix& matrix, const TourOptions& tour, const GaSettings& ga,
                                        const SolveOnDemand& solve_on_demand) {
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(configs.size());
  const int kb = std::min(kBaselineNeighbours, n - 1);
  SequencingOutcome out;

  // Baseline 1: shortest tour through the task points (Euclidean distances computed on the fly).
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const SymmetricTsp by_distance_form = make_sparse_symmetric_tsp(
      n, {}, flatten(nearest_other_points(points, kb), kb), kb,
      [&points](int a, int b) { return (points[u(a)] - points[u(b)]).norm(); }, (hi - lo).norm());
  const std::vector<int> distance_order =
      canonical(solve_symmetric_tsp(by_distance_form, with_progress(ga, "min_distance GA")).best.order, tour);

  // Baseline 2: least joint travel Σ|Δq|; transfers known to be infeasible are forbidden for it.
  std::vector<JointVec> qs;
  for (const Configuration& c : configs) qs.push_back(c.q);
  JointVec qlo = qs.front(), qhi = qs.front();
  for (const JointVec& q : qs) qlo = qlo.cwiseMin(q), qhi = qhi.cwiseMax(q);
  const auto travel = [&qs](int a, int b) { return (qs[u(a)] - qs[u(b)]).cwiseAbs().sum(); };
  std::vector<std::vector<int>> joint = nearest_other_points(qs, kb);
  for (std::size_t a = 0; a < joint.size(); ++a)  // the k-d tree ranks by L2; the baseline's metric is L1
    std::stable_sort(joint[a].begin(), joint[a].end(),
                     [&](int x, int y) { return travel(static_cast<int>(a), x) < travel(static_cast<int>(a), y); });
  std::vector<SparseEdge> infeasible;
  for (std::size_t s = 0; s < matrix.slots(); ++s)
    if (matrix.solved[s] && !is_feasible(matrix.results[s].status)) {
      const auto [a, b] = matrix.pair_of(s);
      infeasible.push_back({a, b, kInf});
    }
  const SymmetricTsp by_angle_form =
      make_sparse_symmetric_tsp(n, infeasible, flatten(joint, kb), kb, travel, (qhi - qlo).sum());
  const std::vector<int> angle_order =
      canonical(solve_symmetric_tsp(by_angle_form, with_progress(ga, "min_angle GA")).best.order, tour);

  // Both baselines are timed on exact transfers: solve what they need outside the matrix.
  for (const std::vector<int>* order : {&distance_order, &angle_order}) {
    const std::vector<ConfigPair> need = missing_tour_pairs(matrix, *order, true);
    if (!need.empty() && solve_on_demand) solve_on_demand(matrix, need);
  }

  // The minimum-time tour, seeded with both baselines; then on-demand rounds (see kOnDemandRounds).
  std::vector<std::vector<int>> seeds{distance_order, angle_order};
  const BoundedGa bounded = bound_min_time(min_time_bound_problem(matrix, configs, tour), ga, tour.exact_times);
  // The pairs the last rerun's tour needs are solved too (a 10,000-point run whose third rerun
  // found two new ones ended with exit 3 before), so the reported tour is timed on exact ones.
  for (int round = 0;; ++round) {
    out.ga = solve_symmetric_tsp(time_form(matrix), with_progress(bounded.ga, "min_time GA"), seeds);
    const std::vector<ConfigPair> need = missing_tour_pairs(matrix, out.ga.best.order, true);
    if (need.empty() || !solve_on_demand) break;
    spdlog::info("sequencing: the tour needs {} transfers outside the candidate set; solving them", need.size());
    solve_on_demand(matrix, need);
    if (round >= kOnDemandRounds) break;
    seeds.push_back(out.ga.best.order);
  }
  Tour& best = out.ga.best;
  best.order = canonical(best.order, tour);
  best.nodes = best.order;
  out.min_time = evaluate_tour("min_time", best.order, best.nodes, matrix, true);
  best.cost = out.min_time.total_time;
  if (!std::isfinite(best.cost))
    throw InfeasibleError("no tour with finite motion time exists on the candidate transfers and the ones solved on "
                          "demand: some task points cannot be connected (see the infeasible pairs with "
                          "`robotour inspect`, or raise sequence.candidates)");
  out.min_distance = evaluate_tour("min_distance", distance_order, distance_order, matrix, true);
  out.min_angle = evaluate_tour("min_angle", angle_order, angle_order, matrix, true);
  out.gap = make_tour_gap(out.min_time.total_time, bounded.bound, candidate_bound(matrix, configs, tour));
  out.bound_seconds = bounded.seconds;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("sequencing (sparse): min_time {:.4f} s, min_distance {:.4f} s, min_angle {:.4f} s ({} generations, {})",
               out.min_time.total_time, out.min_distance.total_time, out.min_angle.total_time, out.ga.generations,
               out.ga.stop_reason);
  return out;
}

namespace {

// Neighbour lists of the clustered baselines: this many nearest configurations in joint space
// (or task points), plus room for the other configurations of the same point, which the
// cluster-level lists skip.
constexpr int kClusterBaselineNeighbours = 10;
// A pair the sparse matrix does not hold is priced, for the GA only, by a pessimistic estimate:
// kUnlistedMargin × (the held pairs' 90th-percentile ratio of exact time to the velocity-limit
// bound max_j |Δq_j| / q̇_max,j) × that bound. A constant penalty instead left tours stuck on
// a missing pair with the rest bent round it (+7 % on planar tests, tests/unit/test_ga_sparse.cpp);
// an estimate lets the GA take a missing pair only where it pays by far, and such a pair is then
// solved exactly on demand before any tour is timed.
constexpr double kUnlistedMargin = 2.0;
constexpr double kRatioQuantile = 0.9;

int clusters_of(const std::vector<Configuration>& configs) {
  int m = 0;
  for (const Configuration& c : configs) m = std::max(m, c.point + 1);
  return m;
}

std::vector<int> cluster_ids(const std::vector<Configuration>& configs) {
  std::vector<int> ids;
  ids.reserve(configs.size());
  for (const Configuration& c : configs) ids.push_back(c.point);
  return ids;
}

// The velocity-limit lower bound of a transfer's time, per configuration pair.
struct SpeedBound {
  std::vector<Eigen::VectorXd> scaled;  // q / q̇_max
  double operator()(int a, int b) const { return (scaled[u(a)] - scaled[u(b)]).cwiseAbs().maxCoeff(); }
};

SpeedBound speed_bound(const std::vector<Configuration>& configs, const Eigen::VectorXd& limits) {
  SpeedBound s;
  for (const Configuration& c : configs) {
    Eigen::VectorXd q = c.q;
    s.scaled.push_back(limits.size() == q.size() ? Eigen::VectorXd(q.cwiseQuotient(limits)) : q);
  }
  return s;
}

// True when every pair held both ways has the same time both ways (a model without friction):
// then a held pair's reverse is priced at its time even where only one way was solved.
bool held_times_symmetric(const TransferMatrix& m) {
  for (std::size_t s = 0; s < m.slots(); ++s) {
    if (!m.solved[s]) continue;
    const auto [a, b] = m.pair_of(s);
    const std::size_t back = m.index(b, a);
    if (back == TransferMatrix::npos || !m.solved[back]) continue;
    const double t = m.results[s].time, tb = m.results[back].time;
    if (!(t == tb || (!std::isfinite(t) && !std::isfinite(tb)))) return false;
  }
  return true;
}

// The held pairs of the sparse time problems: solved ones between different points at their time
// (+inf infeasible), mirrored for a frictionless model (a held pair's reverse has the same time);
// neighbour lists are each configuration's held partners.
struct HeldPairs {
  std::vector<ListedCost> pairs;
  std::vector<std::vector<int>> neighbours;
  std::vector<double> ratios;  // exact time / velocity-limit bound of the feasible held pairs
  double largest = 0.0;        // the largest finite held time
  double widest = 0.0;         // the largest velocity-limit bound any pair can have
};

HeldPairs held_pairs(const TransferMatrix& m, const std::vector<Configuration>& configs, const SpeedBound& bound) {
  const int n = m.size;
  HeldPairs h;
  h.neighbours.resize(u(n));
  const bool mirror = held_times_symmetric(m);
  for (int a = 0; a < n; ++a)
    for (std::size_t s = m.row_start[u(a)]; s < m.row_start[u(a) + 1]; ++s) {
      const int b = m.column[s];
      if (!m.solved[s] || configs[u(a)].point == configs[u(b)].point) continue;
      const double t = m.results[s].time;
      h.pairs.emplace_back(a, b, t);
      if (mirror) h.pairs.emplace_back(b, a, t);  // the same time as a held b → a
      h.neighbours[u(a)].push_back(b);
      h.neighbours[u(b)].push_back(a);
      if (std::isfinite(t)) {
        h.largest = std::max(h.largest, t);
        if (bound(a, b) > 0.0) h.ratios.push_back(t / bound(a, b));
      }
    }
  Eigen::VectorXd lo = bound.scaled.front(), hi = bound.scaled.front();
  for (const auto& q : bound.scaled) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  h.widest = (hi - lo).maxCoeff();
  for (auto& row : h.neighbours) {
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
  }
  return h;
}

// The time problem on the held pairs, every other pair at the pessimistic estimate above. With
// friction the times are asymmetric and the GA takes the doubled embedding of the sparse form.
TourProblem time_problem(const TransferMatrix& m, const std::vector<Configuration>& configs, const TourOptions& tour,
                         const SpeedBound& bound) {
  const int n = m.size;
  HeldPairs h = held_pairs(m, configs, bound);
  double ratio = 1.0;
  if (!h.ratios.empty()) {
    const auto q = h.ratios.begin() + static_cast<std::ptrdiff_t>(kRatioQuantile * static_cast<double>(h.ratios.size() - 1));
    std::nth_element(h.ratios.begin(), q, h.ratios.end());
    ratio = *q;
  }
  const double scale = kUnlistedMargin * ratio;
  TourProblem p;
  p.cluster = cluster_ids(configs);
  p.closed = tour.closed;
  p.start_cluster = tour.start_point;
  p.sparse = std::make_shared<const SparseCosts>(make_sparse_costs(
      n, std::move(h.pairs), [bound, scale](int a, int b) { return scale * bound(a, b); }, std::move(h.neighbours),
      std::max(h.largest, scale * h.widest), true));
  return p;
}

// Verified transfers keep |q̇_j| ≤ q̇_max,j at every point the verification checks (verification.hpp),
// peaks between the nodes included; this margin covers a peak it might still miss, so that the
// velocity-limit time below is a lower bound of every verified transfer.
constexpr double kVelocityBoundMargin = 1e-6;

// The lower bound of an unsolved pair's time in the bound problems (docs/lower_bounds.md):
// max_j |Δq_j| / q̇_max,j and, with the arm's certified accelerations, the torque-aware
// rest-to-rest bound under speeds raised by the margin; both divided by (1 + margin).
struct TransferTimeBound {
  SpeedBound speed;
  std::shared_ptr<const AccelerationMap> acceleration;  // null: the velocity-limit time alone
  std::vector<JointVec> q;
  JointVec speed_limits;  // q̇_max · (1 + margin)
  double factor = 0.0;    // 1 / (1 + margin), or 0 without velocity limits
  double operator()(int a, int b) const {
    double t = factor * speed(a, b);
    if (acceleration) t = std::max(t, factor * rest_to_rest_transfer_bound(*acceleration, q[u(a)], q[u(b)], speed_limits));
    return t;
  }
  // No pair's bound exceeds it: the bang-coast-bang time is at most d/v + v/A, A at least the
  // smallest cell bound.
  double largest(double widest) const {
    double extra = 0.0;
    if (acceleration)
      for (int j = 0; j < speed_limits.size(); ++j)
        extra = std::max(extra, speed_limits[j] / acceleration->least()[j]);
    return factor * (widest + extra);
  }
};

TransferTimeBound transfer_time_bound(const std::vector<Configuration>& configs, const TourOptions& tour,
                                      const SpeedBound& speed) {
  TransferTimeBound t;
  t.speed = speed;
  const bool have_limits = !configs.empty() && tour.velocity_limits.size() == configs.front().q.size();
  t.factor = have_limits ? 1.0 / (1.0 + kVelocityBoundMargin) : 0.0;
  // A map that proved no bound (an arm whose grid's boxes all stayed unresolved) adds nothing.
  if (have_limits && tour.acceleration && tour.acceleration->dof() == configs.front().q.size() &&
      tour.acceleration->least().allFinite()) {
    t.acceleration = tour.acceleration;
    t.speed_limits = JointVec(tour.velocity_limits * (1.0 + kVelocityBoundMargin));
    for (const Configuration& c : configs) t.q.push_back(c.q);
  }
  return t;
}

// The bound problem of min_time (docs/lower_bounds.md): the held pairs at their exact times and
// every other pair at the transfer-time bound above, a lower bound of any rest-to-rest motion
// that respects the velocity and torque limits. Without the joints' velocity limits only 0 is
// known to be below a time.
// `held_only`: the pairs not held are forbidden instead, the problem of the candidate bound
// (tours over the held pairs only).
TourProblem bound_problem(const TransferMatrix& m, const std::vector<Configuration>& configs, const TourOptions& tour,
                          const SpeedBound& bound, bool held_only = false) {
  const TransferTimeBound time_bound = transfer_time_bound(configs, tour, bound);
  HeldPairs h = held_pairs(m, configs, bound);
  TourProblem p;
  p.cluster = cluster_ids(configs);
  p.closed = tour.closed;
  p.start_cluster = tour.start_point;
  std::function<double(int, int)> unlisted;  // empty: +inf
  if (!held_only) unlisted = time_bound;
  SparseCosts costs = make_sparse_costs(m.size, std::move(h.pairs), std::move(unlisted), std::move(h.neighbours),
                                        std::max(h.largest, time_bound.largest(h.widest)), true);
  // The velocity-limit part alone is the cheap floor of the torque-aware price.
  if (!held_only && time_bound.acceleration) {
    const SpeedBound speed = time_bound.speed;
    const double factor = time_bound.factor;
    costs.unlisted_floor = [speed, factor](int a, int b) { return factor * speed(a, b); };
  }
  p.sparse = std::make_shared<const SparseCosts>(std::move(costs));
  return p;
}

// The candidate bound of the final matrix (after every on-demand round): after the GA, so it
// cannot change the tour.
double candidate_bound(const TransferMatrix& m, const std::vector<Configuration>& configs, const TourOptions& tour) {
  const TourBound b = tour_lower_bound(bound_problem(m, configs, tour, speed_bound(configs, tour.velocity_limits), true));
  spdlog::info("lower bound of min_time on the held pairs only: {:.6g} s ({})", b.value, b.method);
  return b.value;
}

TourProblem min_time_bound_problem(const TransferMatrix& m, const std::vector<Configuration>& configs,
                                   const TourOptions& tour) {
  return bound_problem(m, configs, tour, speed_bound(configs, tour.velocity_limits));
}

// Least joint travel Σ|Δq| (the min_angle baseline and the configurations of min_distance):
// computed from the configurations, known-infeasible pairs forbidden, neighbours from a k-d tree.
TourProblem angle_problem(const TransferMatrix& m, const std::vector<Configuration>& configs, const TourOptions& tour) {
  const int n = static_cast<int>(configs.size());
  std::vector<JointVec> qs;
  for (const Configuration& c : configs) qs.push_back(c.q);
  std::size_t most_per_point = 1;
  {
    std::vector<std::size_t> per(u(clusters_of(configs)), 0);
    for (const Configuration& c : configs) most_per_point = std::max(most_per_point, ++per[u(c.point)]);
  }
  const int k = std::min(n - 1, kClusterBaselineNeighbours + static_cast<int>(most_per_point));
  std::vector<ListedCost> infeasible;
  for (std::size_t s = 0; s < m.slots(); ++s)
    if (m.solved[s] && !is_feasible(m.results[s].status)) {
      const auto [a, b] = m.pair_of(s);
      infeasible.emplace_back(a, b, kInf);
      infeasible.emplace_back(b, a, kInf);
    }
  JointVec lo = qs.front(), hi = qs.front();
  for (const JointVec& q : qs) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  TourProblem p;
  p.cluster = cluster_ids(configs);
  p.closed = tour.closed;
  p.start_cluster = tour.start_point;
  std::vector<int> point_of = p.cluster;
  p.sparse = std::make_shared<const SparseCosts>(make_sparse_costs(
      n, std::move(infeasible),
      [qs, point_of](int a, int b) {
        return point_of[u(a)] == point_of[u(b)] ? kInf : (qs[u(a)] - qs[u(b)]).cwiseAbs().sum();
      },
      nearest_other_points(qs, k), (hi - lo).sum(), true));
  return p;
}

// Shortest tour through the task points (one node per point), Euclidean from coordinates.
TourProblem distance_problem(const std::vector<Vec3>& points, const TourOptions& tour) {
  const int m = static_cast<int>(points.size());
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const Vec3& q : points) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  TourProblem p;
  p.closed = tour.closed;
  p.start_cluster = tour.start_point;
  p.sparse = std::make_shared<const SparseCosts>(make_sparse_costs(
      m, {}, [points](int a, int b) { return (points[u(a)] - points[u(b)]).norm(); },
      nearest_other_points(points, std::min(m - 1, kBaselineNeighbours)), (hi - lo).norm(), true));
  return p;
}

}  // namespace

SequencingOutcome sequence_sparse_clustered(const std::vector<Vec3>& points, const std::vector<Configuration>& configs,
                                            TransferMatrix& matrix, const TourOptions& tour, const GaSettings& ga,
                                            const SolveOnDemand& solve_on_demand) {
  const auto start = std::chrono::steady_clock::now();
  SequencingOutcome out;
  const SpeedBound bound = speed_bound(configs, tour.velocity_limits);

  // Baseline 1: shortest tour through the task points; its configurations those of least joint
  // travel for that order. Baseline 2: least joint travel over configurations.
  const TourProblem angle = angle_problem(matrix, configs, tour);
  const GaResult by_distance = solve_tour(distance_problem(points, tour), with_progress(ga, "min_distance GA"));
  const Tour distance_tour = decode_nodes(angle, by_distance.best.order);
  const GaResult by_angle = solve_tour(angle, with_progress(ga, "min_angle GA"));
  for (const Tour* t : {&distance_tour, &by_angle.best}) {
    const std::vector<ConfigPair> need = missing_tour_pairs(matrix, t->nodes, tour.closed);
    if (!need.empty() && solve_on_demand) solve_on_demand(matrix, need);
  }

  // The minimum-time tour, seeded with both baselines. Every pair the GA's tour takes outside
  // the matrix is solved before the next round (and after the last), so the reported tour is
  // timed on exact transfers only.
  std::vector<Tour> seeds{distance_tour, by_angle.best};
  const BoundedGa bounded = bound_min_time(bound_problem(matrix, configs, tour, bound), ga, tour.exact_times);
  for (int round = 0;; ++round) {
    out.ga = solve_tour(time_problem(matrix, configs, tour, bound), with_progress(bounded.ga, "min_time GA"), seeds);
    const std::vector<ConfigPair> need = missing_tour_pairs(matrix, out.ga.best.nodes, tour.closed);
    if (need.empty() || !solve_on_demand) break;
    spdlog::info("sequencing: the tour needs {} transfers outside the candidate set; solving them", need.size());
    solve_on_demand(matrix, need);
    if (round >= kOnDemandRounds) break;
    seeds.push_back(out.ga.best);
  }
  out.min_time = evaluate_tour("min_time", out.ga.best.order, out.ga.best.nodes, matrix, tour.closed);
  out.ga.best.cost = out.min_time.total_time;
  if (!std::isfinite(out.ga.best.cost))
    throw InfeasibleError("no tour with finite motion time exists on the candidate transfers and the ones solved on "
                          "demand: some task points cannot be connected (see the infeasible pairs with "
                          "`robotour inspect`, or raise sequence.candidates)");
  out.min_distance = evaluate_tour("min_distance", distance_tour.order, distance_tour.nodes, matrix, tour.closed);
  out.min_angle = evaluate_tour("min_angle", by_angle.best.order, by_angle.best.nodes, matrix, tour.closed);
  out.gap = make_tour_gap(out.min_time.total_time, bounded.bound, candidate_bound(matrix, configs, tour));
  out.bound_seconds = bounded.seconds;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("sequencing (sparse, {} configurations of {} points): min_time {:.4f} s, min_distance {:.4f} s, "
               "min_angle {:.4f} s ({} generations, {})",
               configs.size(), clusters_of(configs), out.min_time.total_time, out.min_distance.total_time,
               out.min_angle.total_time, out.ga.generations, out.ga.stop_reason);
  return out;
}

}  // namespace robotour
