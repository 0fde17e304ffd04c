#pragma once
// The persistent, content-addressed transfer cache (docs/cache.md): TransferResult records keyed by
// CacheKey, kept in one HDF5 main file plus append-only segment files next to it.
//
// Crash safety: a batch is written to a temporary file, fsync'ed, renamed to a unique segment
// name and the directory fsync'ed, so after kill -9 at any instant every segment on disk is
// complete and at most the batch being written is lost. Compaction merges the segments into a
// new main file by the same write-then-rename, under an flock on "<main>.lock" so that two
// processes never compact at once. Every file carries a checksum of its records; a segment that
// cannot be read is ignored (and reported by warnings()), a main file that is not a robotour
// cache or is damaged is an InputError and is never overwritten.
//
// Layout of a cache file (main or segment), schema "robotour.cache/3", sealed (io/file_seal.hpp):
//   / attrs schema, kind ("main"|"segment"), solver_version, count, checksum (XXH3-64, hex)
//   /records/key uint64[n,2] (hi, lo), context uint64[n], and one dataset per TransferResult
//            field of kTransferResultFields (solvers/transfer/transfer_fields.hpp, written by
//            io/transfer_columns.*): time, straight_time, solve_seconds, path_length,
//            angular_travel, alpha, max_torque_ratio, max_velocity_ratio float64[n],
//            slopes float64[n,6], status int8[n] (index into status_names str[k]),
//            iterations, evaluations int32[n], message str[n], via float64[n,3] and
//            via_slopes float64[n,6] (NaN: no detour; absent from robotour.cache/2 files)
//   The checksum hashes the fields in table order, each kind as robotour.cache/1 always did, so
//   files written before the table existed still verify. A new field means a new schema.
//   /contexts/fingerprint uint64[m], description str[m]   (CacheContext labels for inspect)
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/cache_key.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

inline constexpr const char* kCacheSchema = "robotour.cache/3";
// Files of the previous schema lack the detour columns (optional fields): they read as results
// without detours, which is what that schema's writers produced.
inline constexpr const char* kPreviousCacheSchema = "robotour.cache/2";

struct CacheRecord {
  CacheKey key;
  std::uint64_t context = 0;  // CacheContext::fingerprint of the job that solved it (0: unknown)
  TransferResult result;
};

class TransferCache {
 public:
  // Compaction runs when more than this many readable segments exist (on open or after append).
  static constexpr std::size_t kMaxSegments = 16;

  // Creates the parent directory and an empty main file as needed. Throws InputError for a main
  // file that is unreadable, not a robotour cache, of another schema, truncated or corrupted.
  static TransferCache open(const std::string& path);
  // For inspection: never creates, writes or compacts anything; the main file must exist.
  static TransferCache open_read_only(const std::string& path);

  TransferCache(TransferCache&&) noexcept;
  TransferCache& operator=(TransferCache&&) noexcept;
  ~TransferCache();

  // Safe to call from many threads at once, also while another thread appends.
  std::optional<TransferResult> find(const CacheKey& key) const;
  // Writes the records whose keys are new as one segment; durable on return. Records with a key
  // already present are skipped (first wins). Throws std::invalid_argument for a NaN time and
  // h5::Error / std::system_error when the disk write fails (nothing is then added).
  void append_batch(const std::vector<std::pair<CacheKey, TransferResult>>& batch);
  void append_batch(const std::vector<std::pair<CacheKey, TransferResult>>& batch,
                    const CacheContext& context);
  // Merges all segments on disk into a new main file (write-then-rename). Throws on failure
  // (the cache stays usable); the automatic compaction after append_batch reports its failures
  // through warnings() instead.
  void compact();

  std::size_t size() const;           // distinct records (main + segments)
  std::size_t main_entries() const;   // of which read from the main file at the last open/compaction
  std::size_t segment_count() const;  // readable segment files not yet compacted
  const std::string& path() const;
  bool read_only() const;
  std::vector<CacheRecord> records() const;               // in file order, main first
  std::map<std::uint64_t, std::string> contexts() const;  // fingerprint → description
  // Files that were ignored (unreadable segment, unfinished temporary file) and why.
  std::vector<std::string> warnings() const;

 private:
  struct State;
  explicit TransferCache(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace robotour
