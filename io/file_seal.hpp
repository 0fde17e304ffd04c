#pragma once
// A whole-file checksum ("seal") kept in the HDF5 user block of the files robotour reads back
// (the transfer cache's main file and segments, docs/cache.md).
//
// Why: the HDF5 library trusts the structure of the files it opens, and a truncated, overwritten
// or bit-flipped file can crash it (a damaged global heap made H5Dread copy out of bounds in a
// fuzzing run). Checking a checksum of every byte before HDF5 sees the file means damage is
// reported as a clean error instead; only files exactly as robotour wrote them reach HDF5.
//
// Layout: the first kSealBytes of the file are the HDF5 user block, which HDF5 reserves and never
// interprets. After HDF5 has closed the file, seal_file() writes there a text header
//   "robotour-seal/1\nbytes <file size>\nxxh3-64 <16 hex digits>\n"
// (zero-padded), the XXH3-64 hash covering bytes [kSealBytes, end of file).
#include <cstddef>
#include <string>

namespace robotour {

// HDF5 user block size of sealed files (HDF5 requires a power of two ≥ 512).
inline constexpr std::size_t kSealBytes = 512;

// Writes the seal into the user block of `image`, the bytes of an HDF5 file created with a user
// block of kSealBytes (h5::File::create_in_memory, then image()), before it is written to disk.
void seal_image(std::string& image);

// Writes the seal into the user block of `path`, an HDF5 file created with a user block of
// kSealBytes and already closed. Throws std::system_error when the file cannot be read or written.
void seal_file(const std::string& path);

// Throws std::runtime_error saying what is wrong unless `path` carries a seal that matches its
// contents. Reads the file in chunks (constant memory).
void check_seal(const std::string& path);

}  // namespace robotour
