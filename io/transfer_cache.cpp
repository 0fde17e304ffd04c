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
#include <unordered_map>

#include "io/file_bytes.hpp"
#include "io/file_seal.hpp"
#include "io/hdf5_util.hpp"
#include "io/input_error.hpp"

namespace robotour {

namespace fs = std::filesystem;

namespace {

constexpr TransferStatus kAllStatuses[] = {TransferStatus::optimal, TransferStatus::straight,
                                           TransferStatus::fallback, TransferStatus::infeasible,
                                           TransferStatus::degenerate};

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
    const TransferResult& t = r.result;
    put_u64(r.key.hi);
    put_u64(r.key.lo);
    put_u64(r.context);
    for (double v : {t.time, t.straight_time, t.solve_seconds, t.path_length, t.angular_travel, t.alpha,
                     t.max_torque_ratio, t.max_velocity_ratio})
      put_d(v);
    for (double v : t.slopes) put_d(v);
    const char* status = to_string(t.status);
    put(status, std::strlen(status) + 1);
    put_u64(static_cast<std::uint64_t>(t.iterations));
    put_u64(static_cast<std::uint64_t>(t.evaluations));
    put_u64(t.message.size());
    put(t.message.data(), t.message.size());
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
  std::vector<double> time, straight, seconds, length, travel, alpha, torque, velocity, slopes;
  std::vector<std::int8_t> status;
  std::vector<std::int32_t> iterations, evaluations;
  std::vector<std::string> message;
  key.reserve(2 * n);
  slopes.reserve(6 * n);
  for (const CacheRecord& r : c.records) {
    const TransferResult& t = r.result;
    key.push_back(r.key.hi);
    key.push_back(r.key.lo);
    context.push_back(r.context);
    time.push_back(t.time);
    straight.push_back(t.straight_time);
    seconds.push_back(t.solve_seconds);
    length.push_back(t.path_length);
    travel.push_back(t.angular_travel);
    alpha.push_back(t.alpha);
    torque.push_back(t.max_torque_ratio);
    velocity.push_back(t.max_velocity_ratio);
    slopes.insert(slopes.end(), t.slopes.begin(), t.slopes.end());
    status.push_back(static_cast<std::int8_t>(t.status));
    iterations.push_back(t.iterations);
    evaluations.push_back(t.evaluations);
    message.push_back(t.message);
  }
  std::vector<std::string> status_names;
  for (TransferStatus s : kAllStatuses) {
    if (static_cast<std::size_t>(s) != status_names.size())
      throw std::logic_error("TransferStatus values must be 0, 1, 2, ... for the cache encoding");
    status_names.emplace_back(to_string(s));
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
    g.write("time", time);
    g.write("straight_time", straight);
    g.write("solve_seconds", seconds);
    g.write("path_length", length);
    g.write("angular_travel", travel);
    g.write("alpha", alpha);
    g.write("max_torque_ratio", torque);
    g.write("max_velocity_ratio", velocity);
    g.write("slopes", slopes, {n, 6});
    g.write("status", status);
    g.write("status_names", status_names);
    g.write("iterations", iterations);
    g.write("evaluations", evaluations);
    g.write("message", message);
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
  if (schema != kCacheSchema)
    throw std::runtime_error("schema is '" + schema + "', this robotour reads '" + kCacheSchema + "'");
  const int count = f.int_attribute("count");
  const std::string checksum = f.string_attribute("checksum");
  if (count < 0) throw std::runtime_error("negative record count");
  const std::size_t n = static_cast<std::size_t>(count);

  const h5::Group g = f.open_group("records");
  auto doubles = [&](const char* name, std::size_t per_record) {
    h5::Array<double> a = g.read_double(name);
    if (a.data.size() != n * per_record)
      throw std::runtime_error(std::string("records/") + name + " has the wrong length");
    return a.data;
  };
  const auto key = g.read_uint64("key").data;
  const auto context = g.read_uint64("context").data;
  const auto status = g.read_int8("status").data;
  const auto iterations = g.read_int("iterations").data;
  const auto evaluations = g.read_int("evaluations").data;
  const auto message = g.read_string("message").data;
  if (key.size() != 2 * n || context.size() != n || status.size() != n || iterations.size() != n ||
      evaluations.size() != n || message.size() != n)
    throw std::runtime_error("record datasets disagree with the record count");
  const auto time = doubles("time", 1), straight = doubles("straight_time", 1),
             seconds = doubles("solve_seconds", 1), length = doubles("path_length", 1),
             travel = doubles("angular_travel", 1), alpha = doubles("alpha", 1),
             torque = doubles("max_torque_ratio", 1), velocity = doubles("max_velocity_ratio", 1),
             slopes = doubles("slopes", 6);
  std::vector<TransferStatus> status_of_code;
  for (const std::string& name : g.read_string("status_names").data) {
    try {
      status_of_code.push_back(transfer_status_from_string(name));
    } catch (const std::invalid_argument&) {
      throw std::runtime_error("unknown transfer status '" + name + "'");
    }
  }

  FileContents c;
  c.records.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    CacheRecord& r = c.records[i];
    r.key = CacheKey{key[2 * i], key[2 * i + 1]};
    r.context = context[i];
    TransferResult& t = r.result;
    t.time = time[i];
    t.straight_time = straight[i];
    t.solve_seconds = seconds[i];
    t.path_length = length[i];
    t.angular_travel = travel[i];
    t.alpha = alpha[i];
    t.max_torque_ratio = torque[i];
    t.max_velocity_ratio = velocity[i];
    std::copy_n(slopes.begin() + static_cast<std::ptrdiff_t>(6 * i), 6, t.slopes.begin());
    if (status[i] < 0 || static_cast<std::size_t>(status[i]) >= status_of_code.size())
      throw std::runtime_error("status code out of range");
    t.status = status_of_code[static_cast<std::size_t>(status[i])];
    t.iterations = iterations[i];
    t.evaluations = evaluations[i];
    t.message = message[i];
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
