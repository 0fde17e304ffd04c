// Quality of the default path optimiser against the best verified time any robotour
// configuration finds for the same pair (the acceptance table, bench/RESULTS.md).
//
//   bench_transfer_quality [--sets paper8,task25,random200,tilted20] [--heavy] [--ipopt]
//                          [--best-known FILE] [--update] [--threads N] [--starts S] [--tolerance T]
//                          [--start-tolerance T] [--same-basin-distance D] [--max-iterations I]
//                          [--pairs A-B,C-D] [--solver-per-pair] [--worst K]
//                          [--refine G] [--refine-knots K1,K2,...] [--refine-restarts R]
//                          [--refine-continuation] [--refine-tolerance T] [--refine-family-grids]
//                          [--collocation M] [--collocation-intervals K] [--reference FILE] [--switches]
//
// Pair sets: the ordered pairs of jobs/paper8.yaml and jobs/task25.yaml (front_up, the work plane
// x = 1 m), 200 random plane-to-plane pairs on that plane (seeded), and 20 seeded points on a plane
// tilted 15° about z with a 2 cm clearance (380 pairs); validation sets: random200b/c and
// tilted20b/c (other seeds; the c sets were held out while the current defaults were chosen,
// the b sets were not), puma6 (200 six-axis pairs of jobs/puma560_6dof.yaml), and any job of
// jobs/ by name. "Best known" is the minimum over the
// default result, the stored table (--best-known, one line per pair: set, a, b, time) and, with
// --heavy, 32 starts of 400 iterations each and, with --ipopt, 6 starts of the Ipopt reference.
// --update writes the improved table back. Prints, per set, the gap of the default (or of
// --starts / --max-iterations / ... given here) to the best known: median, p95, worst, and the
// median solve time (wall and thread CPU) and TOPP-RA evaluations per pair. --pairs keeps only the
// listed pairs (point indices a-b) of every set, to study single pairs. --worst K lists, after each
// set's row, its K pairs with the largest gaps and the set's mean evaluations and CPU per pair (the
// median hides a cost that only some pairs pay, such as a polish). --refine G re-times each chosen
// path on a G-interval grid (TransferRefiner) and prints the grid's share before and after: how far
// the matrix time and the refined time lie above the same path timed at N = 400. --collocation M
// solves the free-path reference (docs/collocation.md) on M pairs of each set, spread evenly over
// it, and prints the gap of the default (and of the refined) time to it, and its forward checks;
// --reference FILE keeps the references between runs (the pairs found there are not solved again,
// the new ones are written back), so that refinement variants compare on the same references:
// one line per pair, "set a b T passed solve_seconds end_error end_velocity_error velocity_ratio
// plane" (bench/data/collocation_reference.tsv: task25's 100 and random200's 200 of RESULTS.md).
// --collocation-intervals K sets the reference's knot intervals (CollocationSettings; not with
// --reference, whose references are at the default). --switches prints, per reference solved in
// this run, its torque switches between intervals: how many, how many move one joint alone, and
// the median sine of the angle between the jump in q̈ and q̇.
// --refine-knots K1,K2,... (with --refine) also refines with the richer path of each K interior
// knots (TransferRefiner's B-spline; K = 0 is the sharp grid alone) on the smallest multiple of
// K + 1 at or above G, and prints each one's gain, CPU per pair, its time above the best known (the
// best cubic on the matrix grid, so a negative gap is the refinement's gain over the family and the
// grid) and, with --collocation, its gap to the reference; --refine-restarts R restarts the richer
// path's SLSQP up to R times from its own result (TransferRefiner's `restarts`),
// --refine-continuation runs the nested families up to K first (TransferRefiner's `continuation`:
// 1, 3, 7 for K = 7) and --refine-tolerance T sets the richer path's SLSQP tolerance (default:
// the search's); --refine-family-grids runs the coarser families once each on their own grids,
// the restarts and the tolerance for the last family alone (TransferRefiner's `family_grids`).
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "api/pipeline.hpp"
#include "engine/pipeline/configurations.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/collocation/collocation_solver.hpp"
#include "solvers/transfer/ipopt_optimizer.hpp"
#include "solvers/transfer/transfer_refiner.hpp"
#include "solvers/transfer/transfer_solver.hpp"

using namespace robotour;

namespace {

struct PairSet {
  std::string name;
  RobotModel model;
  std::vector<PlaneObstacle> obstacles;
  std::vector<JointVec> configs;          // the pairs are all ordered pairs of these...
  std::vector<std::pair<int, int>> pairs;  // ...or these, when given
};

void all_ordered_pairs(PairSet& s) {
  for (int a = 0; a < static_cast<int>(s.configs.size()); ++a)
    for (int b = 0; b < static_cast<int>(s.configs.size()); ++b)
      if (a != b) s.pairs.emplace_back(a, b);
}

PairSet from_job(const std::string& name) {
  const JobPlan plan = load_job_plan(std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/" + name + ".yaml", {});
  PairSet s{name, plan.model, plan.cell.planes, {}, {}};
  for (const Configuration& c : compute_configurations(plan)) s.configs.push_back(c.q);
  all_ordered_pairs(s);
  return s;
}

// Points on the plane through `origin` with unit normal n, in the (u, v) rectangle, with their
// front_up configurations (points without one are redrawn).
std::vector<JointVec> plane_configurations(const RobotModel& model, int count, unsigned seed, const Vec3& origin,
                                           const Vec3& n, const Vec3& u, const Vec3& v) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> du(-0.6, 0.6), dv(0.1, 1.1);
  std::vector<JointVec> out;
  while (static_cast<int>(out.size()) < count) {
    const Vec3 p = origin + du(rng) * u + dv(rng) * v;
    (void)n;
    for (const IkSolution& s : solve_ik(model, p))
      if (s.branch == "front_up") {
        out.push_back(s.q);
        break;
      }
  }
  return out;
}

// `count` pairs of random points on the plane x = 1 m (seed 200: the bench set; other seeds:
// validation sets).
PairSet random_plane_pairs(const std::string& name, int count, unsigned seed) {
  PairSet s{name, make_elbow3(), {}, {}, {}};
  PlaneObstacle plane;
  plane.point = Vec3(1.0, 0.0, 0.0);
  plane.normal = Vec3::UnitX();
  s.obstacles = {plane};
  s.configs = plane_configurations(s.model, 2 * count, seed, plane.point, plane.normal, Vec3::UnitY(), Vec3::UnitZ());
  for (int i = 0; i < count; ++i) s.pairs.emplace_back(2 * i, 2 * i + 1);
  return s;
}

// 20 seeded points on a plane tilted 15° about z with a 2 cm clearance, all 380 ordered pairs
// (seed 15: the bench set; others: validation sets).
PairSet tilted_plane_task(const std::string& name, unsigned seed) {
  PairSet s{name, make_elbow3(), {}, {}, {}};
  const double tilt = 15.0 * M_PI / 180.0;
  PlaneObstacle plane;
  plane.point = Vec3(1.0, 0.0, 0.0);
  plane.normal = Vec3(std::cos(tilt), std::sin(tilt), 0.0);  // tilted 15° about z
  plane.clearance = 0.02;
  s.obstacles = {plane};
  const Vec3 along(-std::sin(tilt), std::cos(tilt), 0.0);
  s.configs = plane_configurations(s.model, 20, seed, plane.point, plane.normal, along, Vec3::UnitZ());
  all_ordered_pairs(s);
  return s;
}

// 200 seeded pairs of jobs/puma560_6dof.yaml's configurations (six joints, the drill held along
// the hole normals, both wrist branches × 6 rotations per hole), each between two different holes.
PairSet six_axis_pairs() {
  const JobPlan plan = load_job_plan(std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/puma560_6dof.yaml", {});
  PairSet s{"puma6", plan.model, plan.cell.planes, {}, {}};
  const std::vector<Configuration> configs = compute_configurations(plan);
  for (const Configuration& c : configs) s.configs.push_back(c.q);
  std::mt19937_64 rng(6);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(configs.size()) - 1);
  while (s.pairs.size() < 200) {
    const int a = pick(rng), b = pick(rng);
    if (configs[a].point != configs[b].point) s.pairs.emplace_back(a, b);
  }
  return s;
}

PairSet pair_set(const std::string& name) {
  if (name == "random200") return random_plane_pairs(name, 200, 200);
  if (name == "random200b") return random_plane_pairs(name, 200, 201);
  if (name == "random200c") return random_plane_pairs(name, 200, 202);
  if (name == "tilted20") return tilted_plane_task(name, 15);
  if (name == "tilted20b") return tilted_plane_task(name, 16);
  if (name == "tilted20c") return tilted_plane_task(name, 17);
  if (name == "puma6") return six_axis_pairs();
  return from_job(name);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = p * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  return i + 1 < v.size() ? v[i] + (pos - i) * (v[i + 1] - v[i]) : v[i];
}

// CPU time of the calling thread: on a loaded machine wall time per pair includes waiting for a
// core; a pair is solved start to end on one thread (one TBB task), so this is its own cost.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Solved {
  std::vector<TransferResult> results;
  std::vector<double> cpu_seconds;  // per pair (solver construction included with --solver-per-pair)
};

// As the engine does (engine/pipeline/pair_batch.cpp), one solver per thread is reused for all its pairs,
// so a pair's CPU time excludes building the solver's workspaces (their first page faults cost
// ~10 % of a pair); --solver-per-pair builds one per pair, as the oldest figures of the log were
// measured. `reference`: the Ipopt reference (ipopt_optimizer.hpp) instead of the default optimiser.
Solved solve_all(const PairSet& s, const TransferSettings& settings, bool solver_per_pair, bool reference = false) {
  Solved out{std::vector<TransferResult>(s.pairs.size()), std::vector<double>(s.pairs.size())};
  auto make_solver = [&] {
    return reference ? std::make_unique<TransferSolver>(s.model, s.obstacles, settings, std::make_unique<IpoptPathOptimizer>())
                     : std::make_unique<TransferSolver>(s.model, s.obstacles, settings);
  };
  tbb::enumerable_thread_specific<std::unique_ptr<TransferSolver>> per_thread(make_solver);
  tbb::parallel_for(std::size_t{0}, s.pairs.size(), [&](std::size_t i) {
    std::unique_ptr<TransferSolver>& reused = per_thread.local();  // built outside the timed span
    const double started = thread_cpu_seconds();
    std::unique_ptr<TransferSolver> own = solver_per_pair ? make_solver() : nullptr;
    TransferSolver& solver = solver_per_pair ? *own : *reused;
    out.results[i] = solver.solve(s.configs[s.pairs[i].first], s.configs[s.pairs[i].second]);
    out.cpu_seconds[i] = thread_cpu_seconds() - started;
  });
  return out;
}

using BestKnown = std::map<std::string, double>;  // "set a b" → time
std::string key(const PairSet& s, std::size_t i) {
  return s.name + " " + std::to_string(s.pairs[i].first) + " " + std::to_string(s.pairs[i].second);
}

BestKnown read_best(const std::string& file) {
  BestKnown b;
  std::ifstream in(file);
  std::string set;
  int a, c;
  double t;
  while (in >> set >> a >> c >> t) b[set + " " + std::to_string(a) + " " + std::to_string(c)] = t;
  return b;
}

void improve(BestKnown& best, const PairSet& s, const std::vector<TransferResult>& r) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r[i].time)) continue;
    auto [it, inserted] = best.emplace(key(s, i), r[i].time);
    if (!inserted) it->second = std::min(it->second, r[i].time);
  }
}

// How the richer path runs (TransferRefiner's arguments of the same names).
struct RichOptions {
  int restarts = 0;
  bool continuation = false;
  double tolerance = 0.0;  // 0: the search's
  bool family_grids = false;
};

// The chosen paths re-timed on `grid` intervals (TransferRefiner, with the richer path of `knots`
// interior knots run as `rich` says when knots > 0), one refiner per thread.
std::vector<RefinedTransfer> refine_all(const PairSet& s, const TransferSettings& settings, int grid,
                                        const std::vector<TransferResult>& r, std::vector<double>* cpu_seconds,
                                        int knots = 0, const RichOptions& rich = {}) {
  std::vector<RefinedTransfer> out(r.size());
  if (cpu_seconds) cpu_seconds->assign(r.size(), 0.0);
  tbb::enumerable_thread_specific<std::unique_ptr<TransferRefiner>> per_thread(
      [&] {
        return std::make_unique<TransferRefiner>(s.model, s.obstacles, settings, grid, nullptr, knots, rich.restarts,
                                                 rich.continuation, rich.tolerance, rich.family_grids);
      });
  tbb::parallel_for(std::size_t{0}, r.size(), [&](std::size_t i) {
    TransferRefiner& refiner = *per_thread.local();
    const double started = thread_cpu_seconds();
    out[i] = refiner.refine(s.configs[s.pairs[i].first], s.configs[s.pairs[i].second], r[i]);
    if (cpu_seconds) (*cpu_seconds)[i] = thread_cpu_seconds() - started;
  });
  return out;
}

// The path timed on a grid this fine stands for its continuous limit (the grid's share).
constexpr int kLimitGrid = 400;

void print_refinement(const PairSet& s, const TransferSettings& settings, int grid, const std::vector<TransferResult>& r,
                      std::vector<RefinedTransfer>& refined) {
  std::vector<double> cpu;
  refined = refine_all(s, settings, grid, r, &cpu);
  const std::vector<RefinedTransfer> limit = refine_all(s, settings, kLimitGrid, r, nullptr);
  std::vector<double> before, after, gain, ms;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r[i].time) || !(r[i].time > 0.0)) continue;
    before.push_back(100.0 * (r[i].time / limit[i].result.time - 1.0));
    after.push_back(100.0 * (refined[i].result.time / limit[i].result.time - 1.0));
    gain.push_back(100.0 * (1.0 - refined[i].result.time / r[i].time));
    ms.push_back(1e3 * cpu[i]);
  }
  std::printf("  refine %s at N = %d: grid share (above N = %d) median %.3f %% worst %.3f %% before, median %.3f %% "
              "worst %.3f %% after; gain median %.3f %% max %.3f %%; median CPU %.3f ms/pair\n",
              s.name.c_str(), grid, kLimitGrid, percentile(before, 0.5), percentile(before, 1.0), percentile(after, 0.5),
              percentile(after, 1.0), percentile(gain, 0.5), percentile(gain, 1.0), percentile(ms, 0.5));
}

// One refinement of a set with the richer path of `knots` interior knots.
struct RichRefinement {
  int knots = 0, grid = 0;
  std::vector<RefinedTransfer> refined;
};

// The refinement with the richer path of each of `knots` interior knots: gain over the matrix
// time, the refined time above the best known cubic on the matrix grid (`best`: the best-known
// table after this run's results), and CPU per pair.
std::vector<RichRefinement> print_rich_refinements(const PairSet& s, const TransferSettings& settings, int grid,
                                                   const std::vector<int>& knots, const std::vector<TransferResult>& r,
                                                   const BestKnown& best, const RichOptions& options) {
  std::vector<RichRefinement> out;
  for (const int k : knots) {
    RichRefinement rich{k, (grid + k) / (k + 1) * (k + 1), {}};
    std::vector<double> cpu;
    rich.refined = refine_all(s, settings, rich.grid, r, &cpu, k, options);
    std::vector<double> gain, ms, above_best;
    int richer = 0;
    double total_ms = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!std::isfinite(r[i].time) || !(r[i].time > 0.0)) continue;
      gain.push_back(100.0 * (1.0 - rich.refined[i].result.time / r[i].time));
      above_best.push_back(100.0 * (rich.refined[i].result.time / best.at(key(s, i)) - 1.0));
      ms.push_back(1e3 * cpu[i]);
      total_ms += ms.back();
      if (rich.refined[i].interior_knots > 0) ++richer;
    }
    std::printf("  refine %s with %d interior knots at N = %d: gain median %.3f %% max %.3f %%; the richer path kept "
                "on %d of %zu; CPU ms/pair median %.2f mean %.2f\n",
                s.name.c_str(), k, rich.grid, percentile(gain, 0.5), percentile(gain, 1.0), richer, gain.size(),
                percentile(ms, 0.5), total_ms / static_cast<double>(std::max<std::size_t>(1, ms.size())));
    std::printf("  refine %s with %d interior knots: above the best known (the cubic on the matrix grid) median %.3f %% "
                "p95 %.3f %% worst %.3f %%\n",
                s.name.c_str(), k, percentile(above_best, 0.5), percentile(above_best, 0.95), percentile(above_best, 1.0));
    out.push_back(std::move(rich));
  }
  return out;
}

// Collocation references kept from earlier runs (--reference FILE), "set a b" → the figures the
// comparison prints. A reference depends only on the pair and on its warm start, the default
// result, which is deterministic, so a stored one stands for a new solve; the file is only valid
// for the default search it was made with (the bench's --starts and the like included).
struct StoredReference {
  double time = 0.0, seconds = 0.0, end_error = 0.0, end_velocity_error = 0.0, velocity_ratio = 0.0, plane = 0.0;
  bool passed = false;
};
using References = std::map<std::string, StoredReference>;

References read_references(const std::string& file) {
  References out;
  std::ifstream in(file);
  std::string set;
  int a, b, passed;
  StoredReference c;
  while (in >> set >> a >> b >> c.time >> passed >> c.seconds >> c.end_error >> c.end_velocity_error >> c.velocity_ratio >>
         c.plane) {
    c.passed = passed != 0;
    out[set + " " + std::to_string(a) + " " + std::to_string(b)] = c;
  }
  return out;
}

void write_references(const std::string& file, const References& references) {
  std::ofstream out(file);
  out.precision(17);
  for (const auto& [k, c] : references)
    out << k << " " << c.time << " " << (c.passed ? 1 : 0) << " " << c.seconds << " " << c.end_error << " "
        << c.end_velocity_error << " " << c.velocity_ratio << " " << c.plane << "\n";
}

// The free-path reference on `count` pairs spread evenly over the set, warm-started from r; pairs
// found in `stored` are not solved again, and the new ones are added to it. `switches`: print each
// newly solved reference's torque switches.
// A torque step of more than this share of the joint's bound between two intervals is a switch
// (bang-bang torques step by up to twice the bound; a smooth arc by a few per cent per interval).
constexpr double kSwitchShare = 0.5;

void print_collocation(const PairSet& s, const TransferSettings& settings, const CollocationSettings& cs, int count,
                       const std::vector<TransferResult>& r, const std::vector<RefinedTransfer>& refined,
                       const std::vector<RichRefinement>& rich, References& stored, bool switches) {
  std::vector<std::size_t> picked;
  for (int k = 0; k < count && static_cast<std::size_t>(k) < r.size(); ++k)
    picked.push_back(static_cast<std::size_t>(k) * r.size() / static_cast<std::size_t>(std::min<std::size_t>(count, r.size())));
  std::vector<StoredReference> c(picked.size());
  std::vector<char> known(picked.size(), 0);
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const auto it = stored.find(key(s, picked[k]));
    if (it != stored.end()) {
      c[k] = it->second;
      known[k] = 1;
    }
  }
  tbb::enumerable_thread_specific<std::unique_ptr<TransferSolver>> per_thread(
      [&] { return std::make_unique<TransferSolver>(s.model, s.obstacles, settings); });
  const PathGeometry geometry(s.model, s.obstacles);
  tbb::parallel_for(std::size_t{0}, picked.size(), [&](std::size_t k) {
    const std::size_t i = picked[k];
    if (known[k] || !std::isfinite(r[i].time) || !(r[i].time > 0.0)) return;
    const JointVec &qa = s.configs[s.pairs[i].first], &qb = s.configs[s.pairs[i].second];
    const HermitePath path(qa, qb, r[i].slopes);
    const CollocationResult solved = solve_collocation(
        s.model, geometry, warm_start_from_profile(s.model, path, per_thread.local()->verify(qa, qb, r[i].slopes), cs.intervals),
        cs);
    if (switches && solved.check.passed) {
      // The torque switches between the reference's intervals (a joint's torque changing by more
      // than half its bound) and the angle of the jump in q̈ they cause to q̇: along a C2 path q̈
      // can only jump along q̇ (docs/path_optimisers.md, "Why it levels off above the reference").
      const ArmTrajectory& t = solved.trajectory;
      int events = 0, single = 0;
      std::vector<double> sines;
      for (int m = 1; m < t.intervals(); ++m) {
        const JointVec d = t.tau[m] - t.tau[m - 1];
        int joints = 0;
        for (int j = 0; j < s.model.dof(); ++j)
          if (std::abs(d[j]) > kSwitchShare * s.model.torque_limits[j]) ++joints;
        if (joints == 0) continue;
        ++events;
        if (joints == 1) ++single;
        const JointVec dqdd = mass_matrix(s.model, t.q[m]).ldlt().solve(d);
        const JointVec v = t.qd[m].normalized();
        sines.push_back((dqdd - dqdd.dot(v) * v).norm() / dqdd.norm());
      }
      std::printf("  switches %s %d-%d: %d events, %d single-joint, median sin(dqdd, qd) %.3f\n", s.name.c_str(),
                  s.pairs[i].first, s.pairs[i].second, events, single, percentile(sines, 0.5));
    }
    c[k] = {solved.time,
            solved.solve_seconds,
            solved.check.end_position_error,
            solved.check.end_velocity_error,
            solved.check.max_velocity_ratio,
            solved.check.plane_violation,
            solved.check.passed};
  });
  for (std::size_t k = 0; k < picked.size(); ++k)
    if (!known[k] && c[k].time > 0.0) stored[key(s, picked[k])] = c[k];
  std::vector<double> gap, gap_refined, seconds, end_error, velocity;
  std::vector<std::vector<double>> gap_rich(rich.size());
  int passed = 0, solved = 0;
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const std::size_t i = picked[k];
    if (!(c[k].time > 0.0)) continue;
    ++solved;
    seconds.push_back(c[k].seconds);
    end_error.push_back(c[k].end_error);
    velocity.push_back(c[k].velocity_ratio);
    if (!c[k].passed) {
      std::printf("  collocation %s %d-%d: forward check failed (end %.2e rad, %.2e rad/s, |qd|/qd_b %.6f, plane %.2e m)\n",
                  s.name.c_str(), s.pairs[i].first, s.pairs[i].second, c[k].end_error, c[k].end_velocity_error,
                  c[k].velocity_ratio, c[k].plane);
      continue;
    }
    ++passed;
    gap.push_back(100.0 * (r[i].time / c[k].time - 1.0));
    if (!refined.empty()) gap_refined.push_back(100.0 * (refined[i].result.time / c[k].time - 1.0));
    for (std::size_t m = 0; m < rich.size(); ++m)
      gap_rich[m].push_back(100.0 * (rich[m].refined[i].result.time / c[k].time - 1.0));
  }
  std::printf("  collocation %s: %d pairs, %d passed the forward check; default above it median %.3f %% worst %.3f %% "
              "(best %.3f %%)",
              s.name.c_str(), solved, passed, percentile(gap, 0.5), percentile(gap, 1.0), percentile(gap, 0.0));
  if (!gap_refined.empty())
    std::printf("; refined median %.3f %% worst %.3f %%", percentile(gap_refined, 0.5), percentile(gap_refined, 1.0));
  std::printf("; median %.2f s/pair, worst end error %.2e rad, worst |qd|/qd_b %.6f\n", percentile(seconds, 0.5),
              percentile(end_error, 1.0), percentile(velocity, 1.0));
  for (std::size_t m = 0; m < rich.size(); ++m)
    std::printf("  collocation %s: refined with %d interior knots (N = %d) above it median %.3f %% worst %.3f %% "
                "(best %.3f %%)\n",
                s.name.c_str(), rich[m].knots, rich[m].grid, percentile(gap_rich[m], 0.5), percentile(gap_rich[m], 1.0),
                percentile(gap_rich[m], 0.0));
}

}  // namespace

int main(int argc, char** argv) {
  std::string sets = "paper8,task25,random200,tilted20", best_file, reference_file;
  bool heavy = false, ipopt = false, update = false, free_space = false;  // --free: drop the obstacles
  bool solver_per_pair = false, switches = false;
  int threads = 2;
  int worst = 0;
  int refine_grid = 0, collocation_pairs = 0;
  RichOptions rich_options;  // --refine-restarts, --refine-continuation, --refine-tolerance, --refine-family-grids
  std::vector<int> refine_knots;  // --refine-knots
  std::string only;  // --pairs a-b,c-d: only these pairs of every set (to study single pairs)
  TransferSettings tested;  // the default unless overridden
  CollocationSettings collocation;  // --collocation-intervals
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return std::string(i + 1 < argc ? argv[++i] : ""); };
    if (a == "--sets") sets = next();
    else if (a == "--heavy") heavy = true;
    else if (a == "--ipopt") ipopt = true;
    else if (a == "--update") update = true;
    else if (a == "--best-known") best_file = next();
    else if (a == "--threads") threads = std::stoi(next());
    else if (a == "--starts") tested.starts = std::stoi(next());
    else if (a == "--max-iterations") tested.max_iterations = std::stoi(next());
    else if (a == "--tolerance") tested.tolerance = std::stod(next());
    else if (a == "--start-tolerance") tested.start_tolerance = std::stod(next());
    else if (a == "--same-basin-distance") tested.same_basin_distance = std::stod(next());
    else if (a == "--free") free_space = true;
    else if (a == "--pairs") only = next();
    else if (a == "--solver-per-pair") solver_per_pair = true;
    else if (a == "--worst") worst = std::stoi(next());
    else if (a == "--refine") refine_grid = std::stoi(next());
    else if (a == "--collocation") collocation_pairs = std::stoi(next());
    else if (a == "--reference") reference_file = next();
    else if (a == "--refine-restarts") rich_options.restarts = std::stoi(next());
    else if (a == "--refine-continuation") rich_options.continuation = true;
    else if (a == "--refine-tolerance") rich_options.tolerance = std::stod(next());
    else if (a == "--refine-family-grids") rich_options.family_grids = true;
    else if (a == "--collocation-intervals") collocation.intervals = std::stoi(next());
    else if (a == "--switches") switches = true;
    else if (a == "--refine-knots") {
      std::stringstream list(next());
      for (std::string item; std::getline(list, item, ',');) refine_knots.push_back(std::stoi(item));
    }
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (!reference_file.empty() && collocation.intervals != CollocationSettings{}.intervals) {
    std::fprintf(stderr, "--reference holds references at the default collocation intervals only\n");
    return 2;
  }
  tbb::global_control threads_limit(tbb::global_control::max_allowed_parallelism, threads);
  BestKnown best = best_file.empty() ? BestKnown{} : read_best(best_file);
  References references = reference_file.empty() ? References{} : read_references(reference_file);
  std::printf("| set | pairs | median gap | p95 gap | worst gap | median ms/pair | median CPU ms/pair | median evaluations |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::stringstream names(sets);
  for (std::string name; std::getline(names, name, ',');) {
    PairSet s = pair_set(name);
    if (free_space) {
      s.obstacles.clear();
      s.name += "-free";
    }
    if (!only.empty()) {
      std::vector<std::pair<int, int>> kept;
      std::stringstream list(only);
      std::set<std::pair<int, int>> wanted;
      for (std::string item; std::getline(list, item, ',');) {
        const std::size_t dash = item.find('-');
        if (dash != std::string::npos) wanted.emplace(std::stoi(item.substr(0, dash)), std::stoi(item.substr(dash + 1)));
      }
      for (const auto& pair : s.pairs)
        if (wanted.count(pair)) kept.push_back(pair);
      s.pairs = kept;
      if (s.pairs.empty()) continue;
    }
    TransferSettings base;
    base.grid = 50;
    tested.grid = base.grid;
    const Solved solved = solve_all(s, tested, solver_per_pair);
    const std::vector<TransferResult>& r = solved.results;
    improve(best, s, r);
    if (heavy) {
      TransferSettings h = base;
      h.starts = 32;
      h.max_iterations = 400;
      improve(best, s, solve_all(s, h, solver_per_pair).results);
    }
    if (ipopt) {
      TransferSettings h = base;
      h.starts = 6;
      improve(best, s, solve_all(s, h, solver_per_pair, true).results);
    }
    std::vector<double> gaps, ms, cpu_ms, evals;
    std::vector<std::pair<double, std::size_t>> ranked;  // (gap, pair), for --worst
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (!std::isfinite(r[i].time)) continue;
      gaps.push_back(100.0 * (r[i].time / best[key(s, i)] - 1.0));
      ranked.emplace_back(gaps.back(), i);
      ms.push_back(1e3 * r[i].solve_seconds);
      cpu_ms.push_back(1e3 * solved.cpu_seconds[i]);
      evals.push_back(r[i].evaluations);
    }
    std::printf("| %s | %zu (%zu feasible) | %.3f %% | %.3f %% | %.3f %% | %.2f | %.2f | %.0f |\n", s.name.c_str(),
                r.size(), gaps.size(), percentile(gaps, 0.5), percentile(gaps, 0.95), percentile(gaps, 1.0),
                percentile(ms, 0.5), percentile(cpu_ms, 0.5), percentile(evals, 0.5));
    if (worst > 0) {
      std::sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
      for (std::size_t k = 0; k < ranked.size() && k < static_cast<std::size_t>(worst); ++k)
        std::printf("  worst %s %d-%d: %.3f %%\n", s.name.c_str(), s.pairs[ranked[k].second].first,
                    s.pairs[ranked[k].second].second, ranked[k].first);
      double evaluations = 0.0, cpu = 0.0;
      for (std::size_t k = 0; k < evals.size(); ++k) {
        evaluations += evals[k];
        cpu += cpu_ms[k];
      }
      std::printf("  mean %s: %.1f evaluations, %.2f CPU ms per pair\n", s.name.c_str(), evaluations / evals.size(),
                  cpu / cpu_ms.size());
    }
    std::vector<RefinedTransfer> refined;
    if (refine_grid > 0) print_refinement(s, tested, refine_grid, r, refined);
    const std::vector<RichRefinement> rich =
        refine_grid > 0 ? print_rich_refinements(s, tested, refine_grid, refine_knots, r, best, rich_options)
                        : std::vector<RichRefinement>{};
    if (collocation_pairs > 0) {
      print_collocation(s, tested, collocation, collocation_pairs, r, refined, rich, references, switches);
      if (!reference_file.empty()) write_references(reference_file, references);
    }
    std::fflush(stdout);
  }
  if (update && !best_file.empty()) {
    std::ofstream out(best_file);
    out.precision(17);
    for (const auto& [k, t] : best) out << k << " " << t << "\n";
  }
  return 0;
}
