// libFuzzer harness: the transfer-cache reader (io/transfer_cache) fed damaged HDF5 files.
// The first input byte picks the role of the rest: even → it is the main file; odd → it is a
// segment next to a valid main file. Seeds are valid files (tests/fuzz/corpus/cache), so the
// mutations are truncations, bit flips and garbage inside real HDF5 structure.
// What must hold (docs/cache.md):
//  - a damaged main file is an InputError naming it, for the read-only and the read-write open,
//    and the read-write open leaves its bytes untouched;
//  - a damaged segment never makes the open fail: it is ignored with a warning, and every record
//    of the valid main file is still there.
#include "tests/fuzz/cache_files.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace fs = std::filesystem;
using robotour::InputError;
using robotour::TransferCache;

namespace {

const robotour::fuzz::ValidCacheFiles& valid_files() {
  static const robotour::fuzz::ValidCacheFiles files =
      robotour::fuzz::make_valid_cache_files(robotour::fuzz::scratch_dir() / "template");
  return files;
}

void write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool as_segment = data[0] & 1;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const robotour::fuzz::ValidCacheFiles& valid = valid_files();
  const fs::path dir = robotour::fuzz::scratch_dir() / "cache";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path main = dir / "transfers.h5";

  if (!as_segment) {
    write_file(main, bytes);
    try {
      (void)TransferCache::open_read_only(main.string()).records();
    } catch (const InputError& e) {
      robotour::fuzz::check_names_a_file(e);
    }
    try {
      (void)TransferCache::open(main.string()).records();
    } catch (const InputError& e) {
      robotour::fuzz::check_names_a_file(e);
      if (robotour::fuzz::file_bytes(main) != bytes) std::abort();  // a damaged main was modified
    }
    return 0;
  }

  write_file(main, valid.main);
  write_file(dir / "transfers.h5.seg-00000000000000000001-1-0.h5", bytes);
  const std::size_t main_records = robotour::fuzz::sample_records(1, 3).size();
  // Neither open may throw: the main file is intact.
  if (TransferCache::open_read_only(main.string()).size() < main_records) std::abort();
  if (TransferCache::open(main.string()).size() < main_records) std::abort();
  return 0;
}
