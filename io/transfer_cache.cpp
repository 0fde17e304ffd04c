// TransferCache: the on-disk protocol (segments, write-then-rename, fsync, flock, compaction)
// and the encoding of records in one cache HDF5 file, with its checksum.
#include "io/transfer_cache.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>
#include <xxhash.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>
#include <system_error>
#include <tuple>
#include <type_traits>
#include <unordered_map>

#include "io/file_bytes.hpp"
#include "io/file_seal.hpp"
#include "io/hdf5_util.hpp"
#include "io/input_error.hpp"
#include "io/transfer_columns.hpp"
#include "solvers/transfer/transfer_fields.hpp"

namespace robotour {

namespace fs = std::filesystem;

namespace {

template <class>
inline constexpr bool kUnhandledKind = false;

// ---- the records of one file -----------------------------------------------------------------

struct FileContents {
  std::vector<CacheRecord> records;
  std::map<std::uint64_t, std::string> contexts;
};

// XXH3-64 over every field of every record, so a damaged file is detected even where HDF5 itself
// would read garbage without complaint.
std::string records_checksum(const std::vector<CacheRecord>& records) {
  XXH3_state_t* st = XXH3_createState();
  XXH3_64bits_reset(st);
  auto put = [&](const void* p, std::size_t n) { XXH3_64bits_update(st, p, n); };
  auto put_u64 = [&](std::uint64_t v) { put(&v, sizeof v); };
  auto put_d = [&](double v) { put_u64(std::bit_cast<std::uint64_t>(v)); };
  for (const CacheRecord& r : records) {
    put_u64(r.key.hi);
    put_u64(r.key.lo);
    put_u64(r.context);
    // In table order; the encoding of each kind is that of robotour.cache/1, so files written
    // before the field table existed still verify.
    for_each_transfer_field([&](const auto& field) {
      using T = typename std::decay_t<decltype(field)>::type;
      const T& v = r.result.*field.member;
      if constexpr (std::is_same_v<T, double>) {
        put_d(v);
      } else if constexpr (std::is_same_v<T, TransferSlopes> || std::is_same_v<T, JointVec>) {
        for (double x : v) put_d(x);
      } else if constexpr (std::is_same_v<T, TransferStatus>) {
        const char* name = to_string(v);
        put(name, std::strlen(name) + 1);
      } else if constexpr (std::is_same_v<T, int>) {
        put_u64(static_cast<std::uint64_t>(v));
      } else if constexpr (std::is_same_v<T, std::string>) {
        put_u64(v.size());
        put(v.data(), v.size());
      } else {
        static_assert(kUnhandledKind<T>, "records_checksum: a TransferResult field of a new kind");
      }
    });
  }
  const XXH64_hash_t h = XXH3_64bits_digest(st);
  XXH3_freeState(st);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void write_cache_file(const std::string& path, const char* kind, const FileContents& c) {
  const std::size_t n = c.records.size();
  std::vector<std::uint64_t> key, context;
  std::vector<TransferResult> results;
  key.reserve(2 * n);
  context.reserve(n);
  results.reserve(n);
  for (const CacheRecord& r : c.records) {
    key.push_back(r.key.hi);
    key.push_back(r.key.lo);
    context.push_back(r.context);
    results.push_back(r.result);
  }
  std::vector<std::uint64_t> fingerprints;
  std::vector<std::string> descriptions;
  for (const auto& [fp, text] : c.contexts) {
    fingerprints.push_back(fp);
    descriptions.push_back(text);
  }

  h5::File f = h5::File::create_in_memory(path, kSealBytes);
  f.set_attribute("schema", kCacheSchema);
  f.set_attribute("kind", kind);
  f.set_attribute("solver_version", kTransferSolverVersion);
  f.set_attribute("count", static_cast<int>(n));
  f.set_attribute("checksum", records_checksum(c.records));
  {
    h5::Group g = f.create_group("records");
    g.write("key", key, {n, 2});
    g.write("context", context);
    write_transfer_columns(g, results,
                           ColumnOptions{{n}, StatusEncoding::codes, {}, false, ColumnOptions::SlopePadding::nan});
    h5::Group ctx = f.create_group("contexts");
    ctx.write("fingerprint", fingerprints);
    ctx.write("description", descriptions);
  }
  std::string image(kSealBytes, '\0');  // the user block, then HDF5's bytes
  image += f.image();
  f.close();
  seal_image(image);
  write_file_bytes(path, image);
}

// Throws h5::Error or std::runtime_error (with the reason) for anything but a complete, intact
// robotour cache file.
FileContents read_cache_file(const std::string& path) {
  if (!h5::File::is_hdf5(path)) throw std::runtime_error("not an HDF5 file");
  check_seal(path);  // before HDF5 parses anything: it can crash on damaged structures
  const h5::File f = h5::File::open_read(path);
  if (!f.has_attribute("schema")) throw std::runtime_error("not a robotour cache (no schema attribute)");
  const std::string schema = f.string_attribute("schema");
  if (schema != kCacheSchema && schema != kPreviousCacheSchema)
    throw std::runtime_error("schema is '" + schema + "', this robotour reads '" + kCacheSchema + "' and '" +
                             kPreviousCacheSchema + "'");
  const int count = f.int_attribute("count");
  const std::string checksum = f.string_attribute("checksum");
  if (count < 0) throw std::runtime_error("negative record count");
  const std::size_t n = static_cast<std::size_t>(count);

  const h5::Group g = f.open_group("records");
  const auto key = g.read_uint64("key").data;
  const auto context = g.read_uint64("context").data;
  if (key.size() != 2 * n || context.size() != n)
    throw std::runtime_error("record datasets disagree with the record count");
  std::vector<TransferResult> results = read_transfer_columns(g, n, StatusEncoding::codes);

  FileContents c;
  c.records.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    CacheRecord& r = c.records[i];
    r.key = CacheKey{key[2 * i], key[2 * i + 1]};
    r.context = context[i];
    r.result = std::move(results[i]);
  }
  if (records_checksum(c.records) != checksum)
    throw std::runtime_error("checksum mismatch (damaged records)");

  const h5::Group ctx = f.open_group("contexts");
  const auto fingerprints = ctx.read_uint64("fingerprint").data;
  const auto descriptions = ctx.read_string("description").data;
  if (fingerprints.size() != descriptions.size()) throw std::runtime_error("contexts disagree in length");
  for (std::size_t i = 0; i < fingerprints.size(); ++i) c.contexts.emplace(fingerprints[i], descriptions[i]);
  return c;
}

// ---- durable file operations -----------------------------------------------------------------

void fsync_path(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0)
    throw std::system_error(errno, std::generic_category(), "cannot open " + p.string() + " to fsync");
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw std::system_error(err, std::generic_category(), "fsync " + p.string());
}

// Writes `contents` so that `target` either keeps its old state or holds the complete new file,
// whatever instant the process dies at.
void write_durably(const fs::path& target, const fs::path& temp, const char* kind,
                   const FileContents& contents) {
  try {
    write_cache_file(temp.string(), kind, contents);
    fsync_path(temp, false);
    fs::rename(temp, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
  fsync_path(target.parent_path(), true);
}

// An flock held for the lifetime of the object; no lock at all when the lock file cannot be
// opened in read-only mode (a cache on read-only media cannot be compacted anyway).
class FileLock {
 public:
  FileLock(const fs::path& path, bool exclusive, bool required) {
    fd_ = ::open(path.c_str(), exclusive ? (O_RDWR | O_CREAT | O_CLOEXEC) : (O_RDONLY | O_CLOEXEC), 0644);
    if (fd_ < 0) {
      if (required)
        throw std::system_error(errno, std::generic_category(), "cannot open lock file " + path.string());
      return;
    }
    while (::flock(fd_, exclusive ? LOCK_EX : LOCK_SH) != 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd_);
      throw std::system_error(err, std::generic_category(), "cannot lock " + path.string());
    }
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the flock
  }

 private:
  int fd_ = -1;
};

std::atomic<unsigned> file_counter{0};

// Unique across processes and threads: time, pid and a per-process counter.
std::string unique_suffix() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  char buf[80];
  std::snprintf(buf, sizeof buf, "%020lld-%d-%u", static_cast<long long>(ns), static_cast<int>(::getpid()),
                file_counter.fetch_add(1));
  return buf;
}

bool process_alive(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

}  // namespace

// ---- TransferCache ---------------------------------------------------------------------------

struct TransferCache::State {
  fs::path main;
  std::string main_text;  // main as a string, for path()
  bool read_only = false;
  mutable std::shared_mutex mutex;  // guards everything below
  std::vector<CacheRecord> records;
  std::unordered_map<CacheKey, std::size_t, CacheKeyHash> index;
  std::map<std::uint64_t, std::string> contexts;
  std::size_t main_entries = 0;
  std::vector<fs::path> segments;  // readable segments merged into `records`
  std::vector<std::string> warnings;

  std::string prefix() const { return main.filename().string(); }
  fs::path dir() const { return main.parent_path(); }
  fs::path lock_path() const { return fs::path(main.string() + ".lock"); }
  fs::path new_segment_path() const { return dir() / (prefix() + ".seg-" + unique_suffix() + ".h5"); }
  fs::path new_temp_path() const { return dir() / (prefix() + ".tmp-" + unique_suffix()); }

  void merge(FileContents&& c) {
    for (CacheRecord& r : c.records) {
      if (index.count(r.key)) continue;  // first wins
      index.emplace(r.key, records.size());
      records.push_back(std::move(r));
    }
    contexts.merge(c.contexts);
  }

  [[noreturn]] void bad_main(const std::string& why) const {
    throw InputError(main.string(), "",
                     "cannot use this transfer cache: " + why +
                         ". It is left untouched; move it away (a new cache is then created) or run with "
                         "--cache none");
  }

  // Reads the main file and every segment from disk, replacing the in-memory state. Segments
  // are read in file-name order (that is, time order). Temporaries of writers that died before
  // their rename are removed when writable (the caller then holds the exclusive lock).
  void load() {
    records.clear();
    index.clear();
    contexts.clear();
    segments.clear();
    warnings.clear();
    try {
      merge(read_cache_file(main.string()));
    } catch (const std::exception& e) {
      bad_main(e.what());
    }
    main_entries = records.size();
    std::vector<fs::path> found;
    for (const fs::directory_entry& e : fs::directory_iterator(dir())) {
      const std::string name = e.path().filename().string();
      if (name.rfind(prefix() + ".seg-", 0) == 0 || name.rfind(prefix() + ".tmp-", 0) == 0)
        found.push_back(e.path());
    }
    std::sort(found.begin(), found.end());
    for (const fs::path& p : found) {
      const std::string name = p.filename().string();
      if (name.rfind(prefix() + ".tmp-", 0) == 0) {
        if (process_alive(temp_owner(name))) continue;  // another process is writing it right now
        std::error_code removed;
        if (!read_only) fs::remove(p, removed);
        warnings.push_back(p.string() + ": unfinished temporary file of an interrupted writer; " +
                           (read_only || removed ? "ignored" : "removed"));
        continue;
      }
      try {
        merge(read_cache_file(p.string()));
        segments.push_back(p);
      } catch (const std::exception& e) {
        warnings.push_back(p.string() + ": unreadable segment ignored (" + e.what() + "); delete it");
      }
    }
  }

  // The pid inside "<prefix>.tmp-<time>-<pid>-<counter>", or -1.
  long temp_owner(const std::string& name) const {
    long long time = 0;
    long pid = -1;
    unsigned counter = 0;
    const std::string rest = name.substr(prefix().size() + 5);
    if (std::sscanf(rest.c_str(), "%lld-%ld-%u", &time, &pid, &counter) != 3) return -1;
    return pid;
  }

  FileContents snapshot() const {
    FileContents c;
    c.records = records;
    c.contexts = contexts;
    return c;
  }

  // Under the exclusive lock: reload from disk (another process may have appended or compacted),
  // write one new main file, then drop the segments it now contains.
  // On failure the in-memory view is left as it was.
  void compact_locked() {
    auto saved = std::make_tuple(records, index, contexts, main_entries, segments, warnings);
    try {
      load();
      write_durably(main, new_temp_path(), "main", snapshot());
    } catch (...) {
      std::tie(records, index, contexts, main_entries, segments, warnings) = std::move(saved);
      throw;
    }
    for (const fs::path& p : segments) fs::remove(p);
    fsync_path(dir(), true);
    segments.clear();
    main_entries = records.size();
  }
};

TransferCache::TransferCache(std::unique_ptr<State> state) : state_(std::move(state)) {}
TransferCache::TransferCache(TransferCache&&) noexcept = default;
TransferCache& TransferCache::operator=(TransferCache&&) noexcept = default;
TransferCache::~TransferCache() = default;

TransferCache TransferCache::open(const std::string& path) {
  auto s = std::make_unique<State>();
  s->main = fs::absolute(path).lexically_normal();
  s->main_text = s->main.string();
  std::error_code ec;
  fs::create_directories(s->dir(), ec);
  if (ec)
    throw InputError(path, "",
                     "cannot create the cache directory " + s->dir().string() + ": " + ec.message());
  try {
    FileLock lock(s->lock_path(), true, true);
    if (!fs::exists(s->main)) write_durably(s->main, s->new_temp_path(), "main", FileContents{});
    s->load();
    if (s->segments.size() > kMaxSegments) s->compact_locked();
  } catch (const std::system_error& e) {
    throw InputError(path, "", std::string("cannot use the transfer cache: ") + e.what());
  } catch (const h5::Error& e) {
    throw InputError(path, "", std::string("cannot create the transfer cache: ") + e.what());
  }
  return TransferCache(std::move(s));
}

TransferCache TransferCache::open_read_only(const std::string& path) {
  auto s = std::make_unique<State>();
  s->main = fs::absolute(path).lexically_normal();
  s->main_text = s->main.string();
  s->read_only = true;
  if (!fs::exists(s->main)) throw InputError(path, "", "no such transfer cache file");
  try {
    FileLock lock(s->lock_path(), false, false);
    s->load();
  } catch (const std::system_error& e) {
    throw InputError(path, "", std::string("cannot read the transfer cache: ") + e.what());
  }
  return TransferCache(std::move(s));
}

std::optional<TransferResult> TransferCache::find(const CacheKey& key) const {
  std::shared_lock lock(state_->mutex);
  const auto it = state_->index.find(key);
  if (it == state_->index.end()) return std::nullopt;
  return state_->records[it->second].result;
}

void TransferCache::append_batch(const std::vector<std::pair<CacheKey, TransferResult>>& batch) {
  append_batch(batch, CacheContext{});
}

void TransferCache::append_batch(const std::vector<std::pair<CacheKey, TransferResult>>& batch,
                                 const CacheContext& context) {
  State& s = *state_;
  if (s.read_only) throw std::logic_error("append_batch on a read-only transfer cache");
  for (const auto& [key, result] : batch)
    if (std::isnan(result.time)) throw std::invalid_argument("a NaN transfer time may not enter the cache");
  std::unique_lock lock(s.mutex);
  FileContents fresh;
  std::unordered_map<CacheKey, bool, CacheKeyHash> in_batch;
  for (const auto& [key, result] : batch) {
    if (s.index.count(key) || !in_batch.emplace(key, true).second) continue;
    fresh.records.push_back(CacheRecord{key, context.fingerprint, result});
  }
  if (fresh.records.empty()) return;
  if (context.fingerprint != 0) fresh.contexts.emplace(context.fingerprint, context.description);
  const fs::path segment = s.new_segment_path();
  write_durably(segment, s.new_temp_path(), "segment", fresh);
  s.segments.push_back(segment);
  s.merge(std::move(fresh));
  if (s.segments.size() > kMaxSegments) {
    // The batch is already durable: a failed compaction must not fail the append. It is retried
    // after the next append.
    try {
      FileLock file_lock(s.lock_path(), true, true);
      s.compact_locked();
    } catch (const std::exception& e) {
      s.warnings.push_back(s.main_text + ": compaction failed (" + e.what() + "); segments kept");
    }
  }
}

void TransferCache::compact() {
  State& s = *state_;
  if (s.read_only) throw std::logic_error("compact on a read-only transfer cache");
  std::unique_lock lock(s.mutex);
  FileLock file_lock(s.lock_path(), true, true);
  s.compact_locked();
}

std::size_t TransferCache::size() const {
  std::shared_lock lock(state_->mutex);
  return state_->records.size();
}

std::size_t TransferCache::main_entries() const {
  std::shared_lock lock(state_->mutex);
  return state_->main_entries;
}

std::size_t TransferCache::segment_count() const {
  std::shared_lock lock(state_->mutex);
  return state_->segments.size();
}

const std::string& TransferCache::path() const { return state_->main_text; }

bool TransferCache::read_only() const { return state_->read_only; }

std::vector<CacheRecord> TransferCache::records() const {
  std::shared_lock lock(state_->mutex);
  return state_->records;
}

std::map<std::uint64_t, std::string> TransferCache::contexts() const {
  std::shared_lock lock(state_->mutex);
  return state_->contexts;
}

std::vector<std::string> TransferCache::warnings() const {
  std::shared_lock lock(state_->mutex);
  return state_->warnings;
}

}  // namespace robotour
