#pragma once
// Writing a whole file with plain POSIX calls, so that every failure (a full disk, an I/O error)
// is an exception naming the file and the system's reason, never a silent short file.
#include <string>

namespace robotour {

// Writes `bytes` to `path` (created or truncated, mode 0644). Throws std::system_error naming the
// path and the reason (e.g. "No space left on device"). Does not fsync.
void write_file_bytes(const std::string& path, const std::string& bytes);

}  // namespace robotour
