// Benchmarks of the transfer cache: key hashing, lookups, durable batch appends (fsync'ed
// segment files), opening a large cache, and compaction. Results: bench/RESULTS.md, "Transfer cache".
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/cache_key.hpp"
#include "io/transfer_cache.hpp"
#include "solvers/robot/presets.hpp"

namespace fs = std::filesystem;
using namespace robotour;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("robotour-bench-cache-" + std::to_string(::getpid())) / name;
  fs::remove_all(p.parent_path() / name);
  fs::create_directories(p.parent_path());
  return p;
}

std::vector<std::pair<CacheKey, TransferResult>> make_batch(std::uint64_t batch, std::size_t size) {
  std::vector<std::pair<CacheKey, TransferResult>> out;
  out.reserve(size);
  for (std::size_t i = 0; i < size; ++i) {
    TransferResult r;
    r.time = 0.5 + 1e-3 * static_cast<double>(i);
    r.straight_time = r.time * 1.03;
    r.status = i % 50 == 0 ? TransferStatus::fallback : TransferStatus::optimal;
    if (r.status == TransferStatus::fallback) r.message = "optimizer stopped: maximum iterations";
    r.slopes = slope_values({0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
    out.emplace_back(CacheKey{batch, i}, r);
  }
  return out;
}

void BM_TransferCacheKey(benchmark::State& state) {
  const CacheContext ctx =
      make_cache_context("elbow3", make_elbow3().fingerprint(),
                         {PlaneObstacle{Vec3(1, 0, 0), Vec3::UnitX(), 0}}, TransferSettings{});
  Vec3 qa(0.1, 0.2, 0.3), qb(-0.3, 0.4, 0.9);
  for (auto _ : state) {
    qa.x() += 1e-9;
    benchmark::DoNotOptimize(transfer_cache_key(ctx, qa, qb));
  }
}
BENCHMARK(BM_TransferCacheKey);

void BM_CacheFindHit(benchmark::State& state) {
  const fs::path file = scratch("find.h5");
  TransferCache cache = TransferCache::open(file.string());
  cache.append_batch(make_batch(0, 10000));
  std::uint64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cache.find(CacheKey{0, i++ % 10000}));
}
BENCHMARK(BM_CacheFindHit);

// One durable append: an HDF5 segment file, fsync of file and directory, rename. Compaction is
// kept out of the loop by compacting while the timer is paused.
void BM_CacheAppendBatch(benchmark::State& state) {
  const fs::path file = scratch("append.h5");
  TransferCache cache = TransferCache::open(file.string());
  const std::size_t size = static_cast<std::size_t>(state.range(0));
  std::uint64_t batch = 0;
  for (auto _ : state) {
    cache.append_batch(make_batch(batch++, size));
    if (cache.segment_count() == TransferCache::kMaxSegments) {
      state.PauseTiming();
      cache.compact();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CacheAppendBatch)->Arg(64)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_CacheOpen(benchmark::State& state) {
  const fs::path file = scratch("open.h5");
  {
    TransferCache cache = TransferCache::open(file.string());
    cache.append_batch(make_batch(0, static_cast<std::size_t>(state.range(0))));
    cache.compact();
  }
  for (auto _ : state) benchmark::DoNotOptimize(TransferCache::open(file.string()).size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CacheOpen)->Arg(10000)->Arg(160000)->Unit(benchmark::kMillisecond);

void BM_CacheCompact(benchmark::State& state) {
  const fs::path file = scratch("compact.h5");
  TransferCache cache = TransferCache::open(file.string());
  cache.append_batch(make_batch(0, static_cast<std::size_t>(state.range(0))));
  cache.compact();
  std::uint64_t batch = 1;
  for (auto _ : state) {
    state.PauseTiming();
    cache.append_batch(make_batch(batch++, 256));
    state.ResumeTiming();
    cache.compact();
  }
}
BENCHMARK(BM_CacheCompact)->Arg(160000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
