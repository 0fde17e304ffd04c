#include "engine/pipeline/tool_orientation.hpp"

#include <charconv>
#include <cmath>
#include <numbers>

namespace robotour {

namespace {
// Beyond this |cos| between the approach axis and world x (30°), projecting x onto the surface
// leaves a short vector whose direction swings fast with the normal; world y is then the reference.
const double kReferenceSwitchCos = std::cos(std::numbers::pi / 6.0);
}  // namespace

Mat3 tool_flange_rotation(const Vec3& surface_normal, double angle_deg) {
  const Vec3 z = -surface_normal;
  const Vec3 world_ref = std::abs(z.x()) > kReferenceSwitchCos ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 ref = (world_ref - world_ref.dot(z) * z).normalized();
  const double angle = angle_deg * std::numbers::pi / 180.0;
  const Vec3 x = std::cos(angle) * ref + std::sin(angle) * z.cross(ref);
  Mat3 r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

std::string rotation_tag(double angle_deg) {
  if (angle_deg == 0.0) angle_deg = 0.0;  // −0 reads as 0
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, angle_deg).ptr;
  std::string tag(1, '@');  // appended, not "@" + string: GCC 12's -Wrestrict misfires on that
  tag.append(buf, end);
  return tag;
}

}  // namespace robotour
