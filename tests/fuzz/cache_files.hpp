#pragma once
// Valid transfer-cache files for the cache-reader harness and its seed corpus: a main file and a
// segment, made through the public TransferCache API (so they follow the current format).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "io/transfer_cache.hpp"

namespace robotour::fuzz {

inline std::vector<std::pair<CacheKey, TransferResult>> sample_records(std::uint64_t batch, int n) {
  std::vector<std::pair<CacheKey, TransferResult>> out;
  for (int i = 0; i < n; ++i) {
    TransferResult r;
    r.time = 1.0 + static_cast<double>(batch) + 0.25 * i;
    r.status = i % 2 ? TransferStatus::optimal : TransferStatus::infeasible;
    r.message = i % 2 ? "" : "torque bound";
    out.emplace_back(CacheKey{batch, static_cast<std::uint64_t>(i)}, r);
  }
  return out;
}

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct ValidCacheFiles {
  std::string main, segment;  // file contents
};

// Builds a cache in `dir` (emptied first): one compacted batch in the main file, one more batch
// as a segment.
inline ValidCacheFiles make_valid_cache_files(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path main = dir / "transfers.h5";
  TransferCache cache = TransferCache::open(main.string());
  cache.append_batch(sample_records(1, 3));
  cache.compact();
  cache.append_batch(sample_records(2, 2));
  ValidCacheFiles files;
  files.main = file_bytes(main);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().rfind("transfers.h5.seg-", 0) == 0) files.segment = file_bytes(e.path());
  return files;
}

}  // namespace robotour::fuzz
