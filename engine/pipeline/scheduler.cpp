#include "engine/pipeline/scheduler.hpp"

#include <chrono>
#include <optional>
#include <spdlog/spdlog.h>

#include "engine/pipeline/cluster.hpp"
#include "engine/pipeline/pair_batch.hpp"
#include "io/cache_key.hpp"
#include "io/transfer_cache.hpp"
#include "solvers/transfer/transfer_solver.hpp"

namespace robotour {

namespace {

// A directed pair to solve. For frictionless models only a < b is solved; b → a is its mirror.
struct PairTask {
  int a, b;
  CacheKey key, mirror_key;
  bool pair_back;  // the layout holds b → a too (always in the dense matrix)
};

}  // namespace

MatrixOutcome solve_transfer_matrix(const RobotModel& model, const CellModel& cell,
                                    const TransferSettings& settings, const std::vector<Configuration>& configs,
                                    const MatrixRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  MatrixOutcome out{TransferMatrix(static_cast<int>(configs.size())), {}, false, 0};
  out.interrupted = !fill_transfer_matrix(model, cell, settings, configs, options, out.matrix, out.stats);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

bool fill_transfer_matrix(const RobotModel& model, const CellModel& cell,
                          const TransferSettings& settings, const std::vector<Configuration>& configs,
                          const MatrixRunOptions& options, TransferMatrix& m, MatrixStats& stats) {
  const bool mirror = !model.has_friction();
  const CacheContext context = make_cell_cache_context(model.name, model.fingerprint(), cell, settings);

  auto key_of = [&](int a, int b) { return transfer_cache_key(context, configs[a].q, configs[b].q); };
  auto store = [&](int a, int b, const TransferResult& r, bool cached) {
    const std::size_t s = m.index(a, b);
    m.results[s] = r;
    m.solved[s] = 1;
    m.from_cache[s] = cached ? 1 : 0;
  };

  // 1. Look everything up; collect what still has to be solved. With a mirror, (a, b) and (b, a)
  // are handled together at the first of them in slot order (a < b whenever both are held).
  std::vector<PairTask> pending;
  std::size_t total = 0;
  for (std::size_t slot = 0; slot < m.slots(); ++slot) {
    const auto [a, b] = m.pair_of(slot);
    if (configs[a].point == configs[b].point) continue;
    ++total;
    if (m.solved[slot]) continue;
    // b → a is solved with a → b when the layout holds it unsolved; one already solved (an
    // on-demand pair whose reverse is a candidate) is left alone, or a → b would never be solved.
    const std::size_t back_slot = mirror ? m.index(b, a) : TransferMatrix::npos;
    const bool pair_back = back_slot != TransferMatrix::npos && !m.solved[back_slot];
    if (pair_back && b < a) continue;  // handled together with (b, a)
    const CacheKey key = key_of(a, b);
    const CacheKey back = mirror ? key_of(b, a) : CacheKey{};
    std::optional<TransferResult> hit = options.cache ? options.cache->find(key) : std::nullopt;
    if (mirror) {
      std::optional<TransferResult> hit_back = options.cache ? options.cache->find(back) : std::nullopt;
      if (!hit && hit_back) hit = mirror_result(*hit_back);
      if (hit) {
        store(a, b, *hit, true);
        ++stats.from_cache;
        if (pair_back) {
          store(b, a, hit_back ? *hit_back : mirror_result(*hit), true);
          ++stats.from_cache;
        }
        continue;
      }
    } else if (hit) {
      store(a, b, *hit, true);
      ++stats.from_cache;
      continue;
    }
    pending.push_back({a, b, key, back, pair_back});
  }
  stats.total = total;

  const auto recount = [&] {
    std::size_t available = 0, failed = 0, detours = 0, on_demand = 0;
    for (std::size_t slot = 0; slot < m.slots(); ++slot) {
      const auto [a, b] = m.pair_of(slot);
      if (configs[a].point == configs[b].point) continue;
      if (m.is_sparse() && m.on_demand[slot]) ++on_demand;
      if (!m.solved[slot]) continue;
      ++available;
      if (!is_feasible(m.results[slot].status)) ++failed;
      if (m.results[slot].has_detour()) ++detours;
    }
    stats.failed = failed;
    stats.detours = detours;
    stats.missing = stats.total - available;
    stats.on_demand = on_demand;
  };
  if (!options.solve_missing || pending.empty()) {
    recount();
    return true;
  }

  // 2. Solve the rest in durable batches.
  spdlog::info("{}: {} configurations, {} directed pairs, {} from cache, {} subproblems to solve{}", options.label,
               configs.size(), stats.total, stats.from_cache, pending.size(), mirror ? " (each mirrored)" : "");
  std::vector<PairQuery> queries;
  queries.reserve(pending.size());
  for (const PairTask& t : pending) queries.push_back({configs[t.a].q, configs[t.b].q});
  // The single writer: runs on the calling thread for every finished batch, whichever rank solved it.
  const PairSink deliver = [&](const std::vector<std::size_t>& indices, const std::vector<TransferResult>& results) {
    std::vector<std::pair<CacheKey, TransferResult>> records;
    for (std::size_t n = 0; n < indices.size(); ++n) {
      const PairTask& t = pending[indices[n]];
      const TransferResult& r = results[n];
      store(t.a, t.b, r, false);
      records.emplace_back(t.key, r);
      ++stats.solved;
      if (mirror) {
        // The mirror is cached even when the layout does not hold b → a: a later tour may need it.
        const TransferResult back = mirror_result(r);
        if (t.pair_back) {
          store(t.b, t.a, back, false);
          ++stats.solved;
        }
        records.emplace_back(t.mirror_key, back);
      }
    }
    if (options.cache && !records.empty()) options.cache->append_batch(records, context);
  };
  Progress progress(options.label, pending.size(), options.progress);
  const PairSolveOptions solve{options.batch_size, options.threads, &progress};
  const bool complete = cluster_size() > 1
                            ? solve_pairs_on_cluster(model, cell, settings, queries, solve, deliver)
                            : solve_pairs_locally(model, cell, settings, queries, solve, deliver);
  progress.finish();
  recount();
  return complete;
}

}  // namespace robotour
