#include "engine/scheduler.hpp"

#include <spdlog/spdlog.h>
#include <chrono>
#include <optional>

#include "engine/cluster.hpp"
#include "engine/pair_batch.hpp"
#include "io/cache_key.hpp"
#include "io/transfer_cache.hpp"
#include "solvers/transfer/transfer_solver.hpp"

namespace robotour {

namespace {

// A directed pair to solve. For frictionless models only a < b is solved; b → a is its mirror.
struct PairTask {
  int a, b;
  CacheKey key, mirror_key;
};

}  // namespace

MatrixOutcome solve_transfer_matrix(const RobotModel& model, const std::vector<PlaneObstacle>& obstacles,
                                    const TransferSettings& settings, const std::vector<Configuration>& configs,
                                    const MatrixRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int k = static_cast<int>(configs.size());
  const bool mirror = !model.has_friction();
  const CacheContext context = make_cache_context(model.name, model.fingerprint(), obstacles, settings);
  MatrixOutcome out{TransferMatrix(k), {}, false, 0};
  TransferMatrix& m = out.matrix;

  auto key_of = [&](int a, int b) { return transfer_cache_key(context, configs[a].q, configs[b].q); };
  auto store = [&](int a, int b, const TransferResult& r, bool cached) {
    m.at(a, b) = r;
    m.solved[m.index(a, b)] = 1;
    m.from_cache[m.index(a, b)] = cached ? 1 : 0;
  };

  // 1. Look everything up; collect what still has to be solved.
  std::vector<PairTask> pending;
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      if (configs[a].point == configs[b].point) continue;
      ++out.stats.total;
      if (mirror && b < a) continue;  // handled together with (b, a)
      const CacheKey key = key_of(a, b);
      const CacheKey back = mirror ? key_of(b, a) : CacheKey{};
      std::optional<TransferResult> hit = options.cache ? options.cache->find(key) : std::nullopt;
      if (mirror) {
        std::optional<TransferResult> hit_back = options.cache ? options.cache->find(back) : std::nullopt;
        if (!hit && hit_back) hit = mirror_result(*hit_back);
        if (hit) {
          store(a, b, *hit, true);
          store(b, a, hit_back ? *hit_back : mirror_result(*hit), true);
          out.stats.from_cache += 2;
          continue;
        }
      } else if (hit) {
        store(a, b, *hit, true);
        ++out.stats.from_cache;
        continue;
      }
      pending.push_back({a, b, key, back});
    }

  if (!options.solve_missing) {
    out.stats.missing = out.stats.total - out.stats.from_cache;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  }

  // 2. Solve the rest in durable batches.
  if (!pending.empty())
    spdlog::info("transfer matrix: {} configurations, {} directed pairs, {} from cache, {} subproblems to solve{}", k,
                 out.stats.total, out.stats.from_cache, pending.size(), mirror ? " (each mirrored)" : "");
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
      ++out.stats.solved;
      if (mirror) {
        const TransferResult back = mirror_result(r);
        store(t.b, t.a, back, false);
        records.emplace_back(t.mirror_key, back);
        ++out.stats.solved;
      }
    }
    if (options.cache && !records.empty()) options.cache->append_batch(records, context);
  };
  Progress progress("transfers", pending.size(), options.progress);
  const PairSolveOptions solve{options.batch_size, options.threads, &progress};
  const bool complete = cluster_size() > 1
                            ? solve_pairs_on_cluster(model, obstacles, settings, queries, solve, deliver)
                            : solve_pairs_locally(model, obstacles, settings, queries, solve, deliver);
  out.interrupted = !complete;
  progress.finish();
  std::size_t available = 0;
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      if (configs[a].point == configs[b].point || !m.solved[m.index(a, b)]) continue;
      ++available;
      if (!is_feasible(m.at(a, b).status)) ++out.stats.failed;
    }
  out.stats.missing = out.stats.total - available;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace robotour
