// Plan: the planner's record read as value types — the tours, the matrix and a tour's trajectory,
// sampled as `robotour run` samples trajectory.csv (engine/output/tour_motion.hpp).
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "api/api_internal.hpp"
#include "engine/output/outputs.hpp"
#include "engine/output/tour_export.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "io/input_error.hpp"

namespace robotour::api {

namespace {

Tour tour_of(const MethodTour& t) {
  return {t.method, t.order, t.configs, t.transfer_times, t.total_time, t.path_length, t.angular_travel};
}

const RunRecord& record(const Plan& plan) {
  if (!plan.impl) throw InputError("argument", "plan", "this plan was not made by plan_tour");
  return plan.impl->run;
}

void check_node(const RunRecord& run, int c, const char* argument) {
  if (c < 0 || c >= run.matrix.size)
    throw InputError("argument", argument, fmt::format("expected a configuration index 0..{}, got {}", run.matrix.size - 1, c));
}

// Held: a pair between two points that the matrix lists and has solved.
bool held(const RunRecord& run, int a, int b) {
  if (run.configs[static_cast<std::size_t>(a)].point == run.configs[static_cast<std::size_t>(b)].point) return false;
  const std::size_t slot = run.matrix.index(a, b);
  return slot != TransferMatrix::npos && run.matrix.solved[slot];
}

}  // namespace

Plan plan_of(RunRecord run, double seconds) {
  Plan p;
  p.min_time = tour_of(run.tours.min_time);
  p.min_distance = tour_of(run.tours.min_distance);
  p.min_angle = tour_of(run.tours.min_angle);
  for (const Configuration& c : run.configs) {
    p.configurations.emplace_back(c.q);
    p.point_of.push_back(c.point);
    p.branch.push_back(c.branch);
  }
  p.points.assign(run.points.begin(), run.points.end());
  p.sparse = run.matrix.is_sparse();
  p.transfers = run.stats.total;
  p.solved = run.stats.solved;
  p.from_cache = run.stats.from_cache;
  p.infeasible = run.stats.failed;
  p.stop_reason = run.tours.ga.stop_reason;
  p.generations = run.tours.ga.generations;
  p.lower_bound = run.tours.gap.lower_bound;
  p.seconds = seconds;
  auto impl = std::make_shared<Plan::Impl>();
  impl->run = std::move(run);
  p.impl = std::move(impl);
  return p;
}

const Tour& Plan::tour(const std::string& method) const {
  if (method == min_time.method) return min_time;
  if (method == min_distance.method) return min_distance;
  if (method == min_angle.method) return min_angle;
  throw Error(kBadInput, "robotour: error: argument: method: expected min_time, min_distance or min_angle, got '" + method + "'");
}

bool Plan::holds(int a, int b) const {
  return reporting_errors([&] {
    const RunRecord& run = record(*this);
    check_node(run, a, "a");
    check_node(run, b, "b");
    return held(run, a, b);
  });
}

Transfer Plan::transfer(int a, int b) const {
  return reporting_errors([&] {
    const RunRecord& run = record(*this);
    check_node(run, a, "a");
    check_node(run, b, "b");
    if (!held(run, a, b))
      throw InputError("argument", "pair", fmt::format("the plan holds no transfer {} -> {} (within one point, or outside "
                                                       "the sparse matrix)", a, b));
    return transfer_of(run.model, run.transfer, run.configs[static_cast<std::size_t>(a)].q,
                       run.configs[static_cast<std::size_t>(b)].q, run.matrix.at(a, b));
  });
}

Eigen::MatrixXd Plan::time_matrix() const {
  return reporting_errors([&] {
    const RunRecord& run = record(*this);
    const int n = run.matrix.size;
    Eigen::MatrixXd out(n, n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        if (a == b)
          out(a, b) = 0.0;
        else if (run.configs[static_cast<std::size_t>(a)].point == run.configs[static_cast<std::size_t>(b)].point)
          out(a, b) = std::numeric_limits<double>::infinity();
        else
          out(a, b) = held(run, a, b) ? run.matrix.at(a, b).time : std::numeric_limits<double>::quiet_NaN();
      }
    return out;
  });
}

Trajectory Plan::sample(const Tour& tour, double rate_hz) const {
  return reporting_errors([&] {
    const RunRecord& run = record(*this);
    check_rate(rate_hz);
    MethodTour t;
    t.method = tour.method;
    t.configs = tour.configurations;
    const std::size_t n = t.configs.size();
    for (int c : t.configs) check_node(run, c, "tour");
    if (n < 2) throw InputError("argument", "tour", fmt::format("expected at least 2 configurations, got {}", n));
    const std::size_t legs = run.closed ? n : n - 1;  // closed: the last transfer returns to the first
    for (std::size_t i = 0; i < legs; ++i) {
      const int a = t.configs[i], b = t.configs[(i + 1) % n];
      if (!held(run, a, b))
        throw InputError("argument", "tour", fmt::format("the plan holds no transfer {} -> {} (position {})", a, b, i));
      if (!is_feasible(run.matrix.at(a, b).status))
        throw InfeasibleError(fmt::format("the tour's transfer {} -> {} (position {}) is infeasible; it has no trajectory",
                                          a, b, i));
    }
    std::vector<TrajectorySample> samples;
    std::vector<int> segment;
    for_each_tour_sample(run.model, tour_legs(run, t), run.transfer, rate_hz, [&](int leg, const TrajectorySample& s) {
      samples.push_back(s);
      segment.push_back(leg);
    });
    Trajectory out = trajectory_of(samples, run.model.dof());
    out.segment = std::move(segment);
    return out;
  });
}

std::string Plan::export_tour(const std::string& format, const std::string& path, const std::string& tour,
                              std::optional<double> rate_hz) const {
  return reporting_errors([&] {
    const RunRecord& run = record(*this);
    ExportRequest request;
    try {
      request.format = export_format_from_string(format);  // the job file's output.export words
    } catch (const std::invalid_argument& e) {
      throw InputError("argument", "format", e.what());
    }
    request.tour = tour;
    request.rate_hz = rate_hz;
    request.out = path;
    return export_run_tour(run, request, "argument");
  });
}

}  // namespace robotour::api
