#include "engine/cli/cli_numbers.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "io/input_error.hpp"

namespace robotour {

std::vector<double> parse_number_list(const std::string& text, const std::string& option, int count,
                                      const std::string& unit, const std::string& expected) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (static_cast<int>(out.size()) >= count) break;
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw InputError("command line", option, "'" + item + "' is not a finite number (" + unit + ")");
    out.push_back(v);
  }
  if (static_cast<int>(out.size()) != count || std::getline(in, item))
    throw InputError("command line", option, "expected " + expected + ", got '" + text + "'");
  return out;
}

JointVec parse_configuration(const std::string& text, const std::string& option, const RobotModel& model) {
  const int dof = model.dof();
  const std::vector<double> v =
      parse_number_list(text, option, dof, "angles in radians",
                        std::to_string(dof) + " comma-separated joint angles (robot '" + model.name + "' has " +
                            std::to_string(dof) + " joints)");
  JointVec q(dof);
  for (int i = 0; i < dof; ++i) q[i] = v[i];
  return q;
}

}  // namespace robotour
