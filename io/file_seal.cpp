// The whole-file checksum in the HDF5 user block (io/file_seal.hpp).
#include "io/file_seal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <xxhash.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace robotour {

namespace {

constexpr const char* kMagic = "robotour-seal/1\n";
constexpr std::size_t kChunk = 1 << 16;  // read size while hashing

class Fd {
 public:
  Fd(const std::string& path, int flags) : fd_(::open(path.c_str(), flags | O_CLOEXEC)) {
    if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "cannot open " + path);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { ::close(fd_); }
  int get() const { return fd_; }

 private:
  int fd_;
};

struct Digest {
  std::uint64_t size = 0;  // bytes of the whole file
  std::uint64_t hash = 0;  // XXH3-64 of bytes [kSealBytes, size)
};

// Hashes everything after the user block; `head` receives the user block (shorter if the file is).
Digest digest(const std::string& path, const Fd& fd, std::string& head) {
  std::unique_ptr<XXH3_state_t, decltype(&XXH3_freeState)> state(XXH3_createState(), XXH3_freeState);
  if (!state || XXH3_64bits_reset(state.get()) != XXH_OK) throw std::bad_alloc();
  std::vector<char> buf(kChunk);
  Digest d;
  head.clear();
  for (;;) {
    const ssize_t got = ::pread(fd.get(), buf.data(), buf.size(), static_cast<off_t>(d.size));
    if (got < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(), "cannot read " + path);
    }
    if (got == 0) break;
    std::size_t from = 0;
    if (d.size < kSealBytes) {
      from = std::min<std::size_t>(static_cast<std::size_t>(got), kSealBytes - d.size);
      head.append(buf.data(), from);
    }
    XXH3_64bits_update(state.get(), buf.data() + from, static_cast<std::size_t>(got) - from);
    d.size += static_cast<std::uint64_t>(got);
  }
  d.hash = XXH3_64bits_digest(state.get());
  return d;
}

std::string seal_text(const Digest& d) {
  char text[kSealBytes] = {};
  std::snprintf(text, sizeof text, "%sbytes %" PRIu64 "\nxxh3-64 %016" PRIx64 "\n", kMagic, d.size, d.hash);
  return std::string(text, sizeof text);
}

}  // namespace

void seal_image(std::string& image) {
  if (image.size() < kSealBytes || image.find_first_not_of('\0', 0) < kSealBytes)
    throw std::logic_error("no empty HDF5 user block of " + std::to_string(kSealBytes) + " bytes to seal");
  const Digest d{image.size(), XXH3_64bits(image.data() + kSealBytes, image.size() - kSealBytes)};
  image.replace(0, kSealBytes, seal_text(d));
}

void seal_file(const std::string& path) {
  const Fd fd(path, O_RDWR);
  std::string head;
  const Digest d = digest(path, fd, head);
  if (d.size < kSealBytes || head.find_first_not_of('\0') != std::string::npos)
    throw std::logic_error(path + ": no empty HDF5 user block of " + std::to_string(kSealBytes) + " bytes to seal");
  const std::string text = seal_text(d);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t put = ::pwrite(fd.get(), text.data() + done, text.size() - done, static_cast<off_t>(done));
    if (put < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(), "cannot write " + path);
    }
    done += static_cast<std::size_t>(put);
  }
}

void check_seal(const std::string& path) {
  const Fd fd(path, O_RDONLY);
  std::string head;
  const Digest d = digest(path, fd, head);
  if (head.compare(0, std::strlen(kMagic), kMagic) != 0)
    throw std::runtime_error(
        "no robotour seal in its first " + std::to_string(kSealBytes) +
        " bytes (another program's file, a cache written before schema robotour.cache/2, or its start overwritten)");
  std::uint64_t size = 0, hash = 0;
  if (std::sscanf(head.c_str() + std::strlen(kMagic), "bytes %" SCNu64 "\nxxh3-64 %" SCNx64, &size, &hash) != 2)
    throw std::runtime_error("damaged seal (its first " + std::to_string(kSealBytes) + " bytes were overwritten)");
  if (size != d.size)
    throw std::runtime_error("damaged: " + std::to_string(d.size) + " bytes where " + std::to_string(size) +
                             " were written (truncated or extended)");
  if (hash != d.hash) throw std::runtime_error("damaged: file checksum mismatch (overwritten or bit-flipped bytes)");
}

}  // namespace robotour
