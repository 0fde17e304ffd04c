// The robot cell's cost (bench/RESULTS.md, "Robot cell"): transfers of a cell job solved with
// the whole-arm check and, on the same pairs, with the planes alone; the collision share of the
// CPU from CollisionData's own clock. Not a Google Benchmark: one pass over a fixed pair set.
//   bench_cell JOB.yaml [PAIRS [STRIDE [TIMES.tsv]]]   (default jobs/cell_ur5/cell_ur5.yaml, 40 pairs, stride 1)
// STRIDE s pairs hole i with hole i + s: longer moves, more of them blocked (what detours are for).
// TIMES.tsv receives each pair's certified time (inf: infeasible), to compare two builds pair by
// pair (bench/compare_pair_times.py).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "api/pipeline.hpp"
#include "engine/pipeline/configurations.hpp"
#include "solvers/transfer/transfer_solver.hpp"

using namespace robotour;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  const std::string job = argc > 1 ? argv[1] : "jobs/cell_ur5/cell_ur5.yaml";
  const int wanted = argc > 2 ? std::atoi(argv[2]) : 40;
  const std::size_t stride = argc > 3 ? static_cast<std::size_t>(std::max(1, std::atoi(argv[3]))) : 1;
  const JobPlan plan = load_job_plan(job, RunOverrides{});
  const std::vector<Configuration> configs = compute_configurations(plan);
  // Pairs between neighbouring holes (the transfers a tour uses most): the first configuration
  // of hole i to the first of hole i + 1.
  std::vector<std::pair<int, int>> pairs;
  std::vector<int> first(plan.points.size(), -1);
  for (int c = 0; c < static_cast<int>(configs.size()); ++c)
    if (first[configs[c].point] < 0) first[configs[c].point] = c;
  for (std::size_t i = 0; i + stride < first.size() && static_cast<int>(pairs.size()) < wanted; ++i)
    pairs.emplace_back(first[i], first[i + stride]);
  std::FILE* times = argc > 4 ? std::fopen(argv[4], "w") : nullptr;
  TransferSolver cell(plan.model, plan.cell.planes, plan.transfer, plan.cell.collision);
  TransferSolver planes(plan.model, plan.cell.planes, plan.transfer);
  std::vector<double> with_ms, without_ms;
  double with_total = 0, collision_total = 0;
  int infeasible = 0, slower = 0, detours = 0;
  double certified_sum = 0.0, detour_seconds = 0.0;
  for (const auto& [a, b] : pairs) {
    const double before = cell.collision_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const TransferResult r = cell.solve(configs[a].q, configs[b].q);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto t1 = std::chrono::steady_clock::now();
    const TransferResult free_space = planes.solve(configs[a].q, configs[b].q);
    without_ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
    with_ms.push_back(1e3 * s);
    with_total += s;
    collision_total += cell.collision_seconds() - before;
    if (times) fmt::print(times, "{}\t{}\t{:.17g}\n", a, b, r.time);
    if (r.has_detour()) {
      ++detours;
      detour_seconds += s;
    }
    if (!std::isfinite(r.time)) {
      fmt::print("  infeasible {} -> {} ({:.1f} s): {}\n", a, b, s, r.message);
      ++infeasible;
      continue;
    }
    certified_sum += r.time;
    if (r.time > free_space.time) ++slower;
  }
  fmt::print("{}: {} pairs, {} configurations, {} pairs checked per path\n", job, pairs.size(), configs.size(),
             plan.cell.collision ? plan.cell.collision->pairs().size() : 0);
  fmt::print("  with the cell   median {:.2f} ms per pair, {:.1f} s in all; collision {:.1f} % of it\n", median(with_ms),
             with_total, 100.0 * collision_total / std::max(with_total, 1e-12));
  fmt::print("  FCL distance queries {} ({:.0f} per pair)\n", cell.collision_queries(),
             static_cast<double>(cell.collision_queries()) / std::max<std::size_t>(pairs.size(), 1));
  const CheckCounts checks = cell.collision_checks();
  fmt::print("  certified checks {} ({} failed): {} queries on the paths that passed, {} on those that failed\n",
             checks.paths, checks.failed, checks.queries_passed, checks.queries_failed);
  fmt::print("  planes only     median {:.2f} ms per pair\n", median(without_ms));
  fmt::print("  infeasible with the cell: {}; slower than without it: {}; sum of the certified times {:.6f} s\n",
             infeasible, slower, certified_sum);
  fmt::print("  detours: {} ({:.1f} s of the solve time)\n", detours, detour_seconds);
  if (times) std::fclose(times);
  return 0;
}
