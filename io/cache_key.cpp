// Canonical byte encoding and XXH3-128 hashing of transfer cache keys. Numbers are encoded as
// little-endian bit patterns (−0.0 folded into +0.0, every NaN into one quiet NaN) so that equal
// inputs give equal keys on any host; strings are length-prefixed so fields cannot run together.
#include "io/cache_key.hpp"

#include <xxhash.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "solvers/transfer/transfer_fields.hpp"

namespace robotour {

namespace {

void put_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

void put_double(std::string& out, double v) {
  if (v == 0.0) v = 0.0;  // −0.0 and +0.0 describe the same configuration
  if (std::isnan(v)) v = std::numeric_limits<double>::quiet_NaN();
  put_u64(out, std::bit_cast<std::uint64_t>(v));
}

void put_vec3(std::string& out, const Vec3& v) {
  for (int k = 0; k < 3; ++k) put_double(out, v[k]);
}

void put_string(std::string& out, const std::string& s) {
  put_u64(out, s.size());
  out += s;
}

void put_int(std::string& out, long long v) { put_u64(out, static_cast<std::uint64_t>(v)); }

// Every setting, by the field table: integers and booleans as 64-bit integers, reals as exact
// bit patterns, enums by name (so reordering an enum cannot alias keys).
void put_settings(std::string& out, const TransferSettings& s) {
  for_each_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    const T& v = s.*field.member;
    if constexpr (std::is_same_v<T, double>)
      put_double(out, v);
    else if constexpr (std::is_enum_v<T>)
      put_string(out, to_string(v));
    else if constexpr (std::is_same_v<T, bool>)
      put_int(out, v ? 1 : 0);
    else
      put_int(out, v);
  });
}

std::string describe(const std::string& robot_name, const std::vector<PlaneObstacle>& obstacles,
                     const TransferSettings& s) {
  std::string out = robot_name + ";";
  const char* separator = " ";
  char buf[64];
  for_each_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    const T& v = s.*field.member;
    if constexpr (std::is_same_v<T, double>)
      *std::to_chars(buf, buf + sizeof buf - 1, v).ptr = '\0';  // shortest exact text: keys differ, so do labels
    else if constexpr (std::is_enum_v<T>)
      std::snprintf(buf, sizeof buf, "%s", to_string(v));
    else if constexpr (std::is_same_v<T, bool>)
      std::snprintf(buf, sizeof buf, "%s", v ? "true" : "false");
    else
      std::snprintf(buf, sizeof buf, "%d", v);
    out += separator + std::string(field.name) + " " + buf;
    separator = ", ";
  });
  std::snprintf(buf, sizeof buf, ", %zu obstacle plane(s); ", obstacles.size());
  return out + buf + kTransferSolverVersion;
}

}  // namespace

std::string CacheKey::to_hex() const {
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(hi),
                static_cast<unsigned long long>(lo));
  return buf;
}

std::optional<CacheKey> CacheKey::from_hex(const std::string& hex) {
  if (hex.size() != 32) return std::nullopt;
  CacheKey key;
  for (std::size_t i = 0; i < 32; ++i) {
    const char c = hex[i];
    int digit;
    if (c >= '0' && c <= '9')
      digit = c - '0';
    else if (c >= 'a' && c <= 'f')
      digit = c - 'a' + 10;
    else if (c >= 'A' && c <= 'F')
      digit = c - 'A' + 10;
    else
      return std::nullopt;
    std::uint64_t& word = i < 16 ? key.hi : key.lo;
    word = (word << 4) | static_cast<std::uint64_t>(digit);
  }
  return key;
}

CacheContext make_cache_context(const std::string& robot_name, const std::string& robot_fingerprint,
                                const std::vector<PlaneObstacle>& obstacles,
                                const TransferSettings& settings) {
  CacheContext c;
  std::string& b = c.canonical;
  put_string(b, "robotour.transfer-key/1");
  put_string(b, kTransferSolverVersion);
  put_string(b, robot_fingerprint);
  put_int(b, static_cast<long long>(obstacles.size()));
  for (const PlaneObstacle& o : obstacles) {
    put_vec3(b, o.point);
    put_vec3(b, o.normal);
    put_double(b, o.clearance);
  }
  put_settings(b, settings);
  c.fingerprint = XXH3_64bits(b.data(), b.size());
  c.description = describe(robot_name, obstacles, settings);
  return c;
}

namespace {
void put_pose(std::string& b, const Pose& p) {
  for (int i = 0; i < 9; ++i) put_double(b, p.rotation.data()[i]);
  put_vec3(b, p.translation);
}
void put_shape(std::string& b, const Shape& shape) {
  put_int(b, static_cast<long long>(shape.index()));
  if (const auto* x = std::get_if<Box>(&shape)) put_vec3(b, x->size);
  if (const auto* x = std::get_if<Cylinder>(&shape)) {
    put_double(b, x->radius);
    put_double(b, x->length);
  }
  if (const auto* x = std::get_if<Sphere>(&shape)) put_double(b, x->radius);
  if (const auto* x = std::get_if<std::shared_ptr<const TriangleMesh>>(&shape)) {
    put_int(b, static_cast<long long>((*x)->vertices.size()));
    for (const Vec3& v : (*x)->vertices) put_vec3(b, v);
    put_int(b, static_cast<long long>((*x)->triangles.size()));
    for (const auto& t : (*x)->triangles)
      for (int i : t) put_int(b, i);
  }
}
}  // namespace

std::string cell_fingerprint(const Cell& cell) {
  std::string b;
  put_string(b, "robotour.cell/1");
  put_int(b, static_cast<long long>(cell.planes.size()));
  for (const PlaneObstacle& o : cell.planes) {
    put_vec3(b, o.point);
    put_vec3(b, o.normal);
    put_double(b, o.clearance);
  }
  put_int(b, static_cast<long long>(cell.obstacles.size()));
  for (const CellObstacle& o : cell.obstacles) {
    put_shape(b, o.shape);
    put_pose(b, o.pose);
  }
  put_int(b, static_cast<long long>(cell.links.size()));
  for (const LinkShape& l : cell.links) {
    put_string(b, l.link);
    put_int(b, l.body);
    put_shape(b, l.shape);
    put_pose(b, l.pose);
  }
  put_int(b, cell.settings.self ? 1 : 0);
  put_double(b, cell.settings.clearance);
  return b;
}

CacheContext make_cell_cache_context(const std::string& robot_name, const std::string& robot_fingerprint,
                                     const CellModel& cell, const TransferSettings& settings) {
  CacheContext c = make_cache_context(robot_name, robot_fingerprint, cell.planes, settings);
  if (!cell.checks_collision()) return c;
  std::string& b = c.canonical;
  put_string(b, cell_fingerprint(cell.collision->cell()));
  // The pairs checked, after the allowed-collision matrix: what the cell's settings made of them.
  put_int(b, static_cast<long long>(cell.collision->pairs().size()));
  for (const CollisionPair& p : cell.collision->pairs()) {
    put_int(b, p.link);
    put_int(b, p.other);
    put_int(b, p.self ? 1 : 0);
  }
  c.fingerprint = XXH3_64bits(b.data(), b.size());
  c.description += ", robot cell with " + std::to_string(cell.collision->cell().obstacles.size()) +
                   " solid obstacle(s) and " + std::to_string(cell.collision->link_count()) + " link shape(s)";
  return c;
}

CacheKey transfer_cache_key(const CacheContext& context, const JointVec& qa, const JointVec& qb) {
  // One value per joint; the joint count is in the context (the robot's fingerprint), so a
  // 3-joint arm's keys are those of before.
  std::string bytes = context.canonical;
  for (int j = 0; j < qa.size(); ++j) put_double(bytes, qa[j]);
  for (int j = 0; j < qb.size(); ++j) put_double(bytes, qb[j]);
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  return CacheKey{h.high64, h.low64};
}

CacheKey transfer_cache_key(const std::string& robot_fingerprint, const std::vector<PlaneObstacle>& obstacles,
                            const TransferSettings& settings, const JointVec& qa, const JointVec& qb) {
  return transfer_cache_key(make_cache_context("", robot_fingerprint, obstacles, settings), qa, qb);
}

}  // namespace robotour
