#pragma once
// Writers of a sampled tour for controllers (docs/exports.md): a ROS 2
// trajectory_msgs/msg/JointTrajectory as YAML, a URScript program that streams servoj, and CSV
// in trajectory.csv's columns. Each takes the samples as the trajectory sampler gives them: every
// transfer sampled at t = 0, 1/rate, 2/rate, ... from its start and exactly at its end, the
// transfers run back to back (the end of one and the start of the next share a time).
#include <string>
#include <vector>

#include "solvers/transfer/trajectory_sampler.hpp"

namespace robotour {

struct ExportSample {
  int transfer = 0;    // 0-based index along the tour
  TrajectorySample s;  // t from the tour's start
};

struct ExportedTour {
  std::string job, robot, tour;            // for the files' header comments
  std::vector<std::string> joint_names;    // the model's joints, in chain order
  double rate_hz = 0;                      // the rate the transfers were sampled at
  std::vector<double> transfer_times;      // each transfer's verified time, s
  std::vector<std::string> transfer_labels;  // "P3 (front_up) -> P7 (front_up)" per transfer
  std::vector<ExportSample> samples;
};

// trajectory.csv's columns (docs/formats.md) at the export's rate; at the run's own rate the file
// is trajectory.csv, byte for byte.
void write_csv_export(const std::string& path, const ExportedTour& tour);

// One JointTrajectory: header (stamp 0 = start on receipt, frame_id ''), joint_names, and a point
// per distinct sample time with positions, velocities, accelerations, effort (the motor torques)
// and time_from_start {sec, nanosec} rounded to the nanosecond. Where one transfer ends and the
// next starts (the same configuration at rest, the same time) one point is written: the end.
void write_ros2_export(const std::string& path, const ExportedTour& tour);

// A URScript program (six joints, UR's order and signs: docs/exports.md): movej to the first
// configuration, then one servoj per controller period 1/rate_hz. Each transfer is streamed as its
// samples k/rate (k = 1, 2, ...) and then its end configuration, so it takes its verified time
// rounded up to whole periods and stops exactly on every task point. Throws std::invalid_argument
// for a tour of another joint count.
void write_urscript_export(const std::string& path, const ExportedTour& tour);

// servoj's tuning in the program: the smallest lookahead UR allows (least delay behind the
// planned motion, which is smooth and needs no extra filtering) and a gain that tracks closely.
inline constexpr double kServojLookahead = 0.03;  // s, UR's range 0.03..0.2
inline constexpr double kServojGain = 1000;       // UR's range 100..2000
inline constexpr int kUrJoints = 6;
// movej to the start: joint speed (rad/s) and acceleration (rad/s²), slow enough to be watched.
inline constexpr double kApproachSpeed = 0.5, kApproachAcceleration = 1.0;

}  // namespace robotour
