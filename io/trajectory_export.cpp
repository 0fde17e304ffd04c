#include "io/trajectory_export.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iterator>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "io/file_bytes.hpp"

namespace robotour {

namespace {

// A joint vector as a flow list, %.12g as trajectory.csv writes its values (~1e-12 relative).
std::string list(const JointVec& v) {
  std::string out = "[";
  for (int j = 0; j < v.size(); ++j) fmt::format_to(std::back_inserter(out), "{}{:.12g}", j ? ", " : "", v[j]);
  out += ']';
  return out;
}

std::int64_t nanoseconds(double t) { return std::llround(t * 1e9); }

}  // namespace

void write_csv_export(const std::string& path, const ExportedTour& tour) {
  const int dof = static_cast<int>(tour.joint_names.size());
  std::string out = "t,segment";
  for (const char* name : {"q", "qd", "qdd", "tau"})
    for (int j = 1; j <= dof; ++j) out += fmt::format(",{}{}", name, j);
  out += ",x,y,z\n";
  for (const ExportSample& e : tour.samples) {
    const TrajectorySample& s = e.s;
    out += fmt::format("{:.9f},{}", s.t, e.transfer);
    for (const JointVec* v : {&s.q, &s.qd, &s.qdd, &s.tau})
      for (int j = 0; j < dof; ++j) fmt::format_to(std::back_inserter(out), ",{:.12g}", (*v)[j]);
    for (int k = 0; k < 3; ++k) fmt::format_to(std::back_inserter(out), ",{:.12g}", s.tip[k]);
    out += '\n';
  }
  write_file_bytes(path, out);
}

void write_ros2_export(const std::string& path, const ExportedTour& tour) {
  std::string out = fmt::format(
      "# trajectory_msgs/msg/JointTrajectory: tour {} of job {} (robot {}), {} transfers sampled at {:g} Hz.\n"
      "# Publish: ros2 topic pub --once /<controller>/joint_trajectory trajectory_msgs/msg/JointTrajectory "
      "\"$(cat {})\"\n"
      "# effort: motor torques (N m) of the planned motion; positions rad, velocities rad/s, accelerations rad/s^2.\n",
      tour.tour, tour.job, tour.robot, tour.transfer_times.size(), tour.rate_hz, "FILE");
  out += "header:\n  stamp: {sec: 0, nanosec: 0}\n  frame_id: ''\njoint_names: [";
  out += fmt::format("{}", fmt::join(tour.joint_names, ", "));
  out += "]\npoints:\n";
  std::int64_t last = -1;
  for (const ExportSample& e : tour.samples) {
    const std::int64_t ns = nanoseconds(e.s.t);
    if (ns <= last) continue;  // the next transfer's start: the same configuration at rest, the same time
    last = ns;
    out += "  - positions: " + list(e.s.q) + "\n    velocities: " + list(e.s.qd) + "\n    accelerations: " +
           list(e.s.qdd) + "\n    effort: " + list(e.s.tau) +
           fmt::format("\n    time_from_start: {{sec: {}, nanosec: {}}}\n", ns / 1000000000, ns % 1000000000);
  }
  write_file_bytes(path, out);
}

void write_urscript_export(const std::string& path, const ExportedTour& tour) {
  if (tour.joint_names.size() != static_cast<std::size_t>(kUrJoints))
    throw std::invalid_argument(fmt::format("URScript drives six-joint UR arms; robot {} has {} joints", tour.robot,
                                            tour.joint_names.size()));
  if (tour.samples.empty()) throw std::invalid_argument("the tour has no samples");
  const double period = 1.0 / tour.rate_hz;
  std::size_t steps = 0;
  for (std::size_t i = 1; i < tour.samples.size(); ++i)
    if (tour.samples[i].transfer == tour.samples[i - 1].transfer) ++steps;
  double verified = 0;
  for (double t : tour.transfer_times) verified += t;
  std::string name = "robotour_" + tour.tour;
  std::string out = fmt::format(
      "# URScript: tour {} of job {} (robot {}), {} transfers, servoj at {:g} Hz (t = {:.9g} s).\n"
      "# Joints in UR's order and signs: {}.\n"
      "# Planned motion time {:.6f} s; streamed in {} periods = {:.6f} s (each transfer ends on a whole period).\n",
      tour.tour, tour.job, tour.robot, tour.transfer_times.size(), tour.rate_hz, period,
      fmt::format("{}", fmt::join(tour.joint_names, ", ")), verified, steps, steps * period);
  out += "def " + name + "():\n";
  out += fmt::format("  movej({}, a={:g}, v={:g})\n", list(tour.samples.front().s.q), kApproachAcceleration,
                     kApproachSpeed);
  const std::string tail = fmt::format(", t={:.9g}, lookahead_time={:g}, gain={:g})\n", period, kServojLookahead, kServojGain);
  for (std::size_t i = 0; i < tour.samples.size(); ++i) {
    const ExportSample& e = tour.samples[i];
    const bool first_of_transfer = i == 0 || tour.samples[i - 1].transfer != e.transfer;
    if (first_of_transfer) {  // at rest where the last transfer ended (or where movej went)
      const std::size_t k = static_cast<std::size_t>(e.transfer);
      out += fmt::format("  # transfer {}: {}, {:.6f} s\n", k + 1,
                         k < tour.transfer_labels.size() ? tour.transfer_labels[k] : std::string(),
                         k < tour.transfer_times.size() ? tour.transfer_times[k] : 0.0);
      continue;
    }
    out += "  servoj(" + list(e.s.q) + tail;
  }
  out += "  stopj(2)\nend\n" + name + "()\n";
  write_file_bytes(path, out);
}

}  // namespace robotour
