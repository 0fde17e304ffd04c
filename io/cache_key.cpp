// Canonical byte encoding and XXH3-128 hashing of transfer cache keys. Numbers are encoded as
// little-endian bit patterns (−0.0 folded into +0.0, every NaN into one quiet NaN) so that equal
// inputs give equal keys on any host; strings are length-prefixed so fields cannot run together.
#include "io/cache_key.hpp"

#include <xxhash.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <type_traits>
#include <variant>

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

void hex_real(std::string& out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a ", v == 0.0 ? 0.0 : v);  // −0 and +0 are the same place
  out += buf;
}
void hex_vec3(std::string& out, const Vec3& v) {
  for (int k = 0; k < 3; ++k) hex_real(out, v[k]);
}
void hex_pose(std::string& out, const Pose& p) {
  out += "pose ";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) hex_real(out, p.rotation(r, c));
  hex_vec3(out, p.translation);
}
void shape_text(std::string& out, const Shape& shape) {
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Box>) {
          out += "box ";
          hex_vec3(out, s.size);
        } else if constexpr (std::is_same_v<T, Cylinder>) {
          out += "cylinder ";
          hex_real(out, s.radius);
          hex_real(out, s.length);
        } else if constexpr (std::is_same_v<T, Sphere>) {
          out += "sphere ";
          hex_real(out, s.radius);
        } else {
          out += "mesh " + std::to_string(s->vertices.size()) + " " + std::to_string(s->triangles.size()) + " ";
          for (const Vec3& v : s->vertices) hex_vec3(out, v);
          for (const auto& t : s->triangles) out += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " ";
        }
      },
      shape);
}

}  // namespace

std::string cell_fingerprint(const Cell& cell) {
  std::string out = "cell/1;obstacles " + std::to_string(cell.obstacles.size()) + ";";
  for (const CellObstacle& o : cell.obstacles) {  // the name only labels messages
    shape_text(out, o.shape);
    hex_pose(out, o.pose);
    out += ";";
  }
  out += "links " + std::to_string(cell.links.size()) + ";";
  for (const LinkShape& l : cell.links) {
    out += std::to_string(l.link.size()) + ":" + l.link + " body " + std::to_string(l.body) + " ";
    shape_text(out, l.shape);
    hex_pose(out, l.pose);
    out += ";";
  }
  out += "clearance ";
  hex_real(out, cell.settings.clearance);
  out += cell.settings.self ? ";self;" : ";no self;";
  out += "detour samples " + std::to_string(cell.settings.detour_samples) + ";";
  std::vector<std::pair<std::string, std::string>> allow;
  for (const auto& [a, b] : cell.settings.allow) allow.emplace_back(std::min(a, b), std::max(a, b));
  std::sort(allow.begin(), allow.end());
  allow.erase(std::unique(allow.begin(), allow.end()), allow.end());
  out += "allow " + std::to_string(allow.size()) + ";";
  for (const auto& [a, b] : allow) out += std::to_string(a.size()) + ":" + a + " " + std::to_string(b.size()) + ":" + b + ";";
  return out;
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
  c.description += "; collision cell (" + std::to_string(cell.collision->cell().obstacles.size()) + " solid(s), " +
                   std::to_string(cell.collision->link_count()) + " link shape(s), " +
                   std::to_string(cell.collision->pairs().size()) + " pair(s) checked)";
  return c;
}

CacheContext make_refined_cache_context(const CacheContext& matrix_context, int refine_grid, int refine_knots) {
  CacheContext c = matrix_context;
  put_string(c.canonical, "refined-grid");
  put_int(c.canonical, refine_grid);
  // Only when the richer path is tried: the sharp grid's keys stay those it always had.
  if (refine_knots != 0) {
    put_string(c.canonical, "refined-knots");
    put_int(c.canonical, refine_knots);
  }
  c.fingerprint = XXH3_64bits(c.canonical.data(), c.canonical.size());
  c.description += "; refined on grid " + std::to_string(refine_grid);
  if (refine_knots != 0) c.description += " with " + std::to_string(refine_knots) + " interior knots";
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
