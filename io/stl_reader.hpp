#pragma once
// Reads an STL file (ASCII or binary) into a TriangleMesh (solvers/collision/cell.hpp): the
// vertices welded by exact equality, so that `closed` (every edge shared by exactly two
// triangles) can be decided, and the scale applied. Bad input throws InputError naming the file.
#include <memory>
#include <string>

#include "solvers/collision/cell.hpp"

namespace robotour {

// Binary or ASCII is decided by size, not by the first bytes: a binary STL's 80-byte header may
// begin with "solid" too, so a file of exactly 84 + 50·n bytes whose count field is n is binary.
// Errors (InputError naming `path`): missing or unreadable file, neither ASCII nor binary STL, no
// triangles, a non-finite vertex (read or after scaling), scale not finite and > 0. Triangles that
// welding collapses (two corners at the same point) are dropped: they bound nothing. An open
// mesh is returned with closed = false; the caller decides whether to warn.
std::shared_ptr<const TriangleMesh> read_stl(const std::string& path, double scale);

}  // namespace robotour
