#pragma once
// Comma-separated numbers given on the command line (joint angles, positions, angles), parsed
// strictly: a malformed or non-finite item, or the wrong count, is an InputError naming the option.
#include <string>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Exactly `count` finite numbers "A,B,C,...". `unit` says what they are in the item error (e.g.
// "angles in radians"); `expected` is the count error's "expected ..." phrase.
std::vector<double> parse_number_list(const std::string& text, const std::string& option, int count,
                                      const std::string& unit, const std::string& expected);

// "A,B,C,..." in radians, one angle per joint of `model`.
JointVec parse_configuration(const std::string& text, const std::string& option, const RobotModel& model);

}  // namespace robotour
