#pragma once
// Candidate stops for a detour (docs/collision.md, "Detours"): when no single Hermite path between
// qa and qb clears the robot cell, the transfer solver tries paths qa → via → qb that stop at a
// collision-free configuration `via` found by sampling, the role a BiRRT plays in RoboTSP.
//
// Every other candidate steps from the joint-space midpoint of qa and qb along an escape
// direction (the caller's: the way out of the cell's closest contact at both ends), by
// kEscapeStep more each time: near a part, a straight joint line leaving a task pose collides
// unless it moves away from the part first. The others are spread around the midpoint in boxes
// that grow over kDetourReachSteps candidates from a small fraction of each joint's range to a
// quarter of it, so that near stops (short detours) come first and far ones (around a large
// obstacle) are still reached. They are drawn from a generator seeded by the values of qa and qb
// alone (splitmix.hpp): the same pair gets the same candidates on any thread, rank or build, and
// the candidates of a smaller `count` are a prefix of a larger one's. Each candidate comes with a
// lower bound on the time of the detour through it (the velocity bounds alone).
#include <functional>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

struct DetourCandidate {
  JointVec via;
  // s: no detour through `via` is faster (0 without velocity bounds); the part of it for via → qb.
  double time_bound = 0.0;
  double second_leg_bound = 0.0;
};

// Half-width of the widest sampling box, as a fraction of each joint's half-range (limited to half
// a turn): a quarter of the range on either side of the midpoint.
inline constexpr double kDetourReach = 0.5;
// Candidates over which the box grows to its widest; later ones all use the widest box.
inline constexpr int kDetourReachSteps = 8;
// Draws per candidate before it is given up (a cell where most of the box collides).
inline constexpr int kDetourDrawsPerCandidate = 16;
// rad (joint-space norm) between the escape candidates, and the share of the random box an
// escape candidate is jittered by, so that its draws differ. On the example cell's infeasible
// neighbour pairs, stops 0.1 rad apart reached none whose lines were clear, 0.3 rad did.
inline constexpr double kEscapeStep = 0.3;
inline constexpr double kEscapeJitter = 0.2;

// Up to `count` configurations within the joint limits for which `is_clear(via)` holds, in draw
// order. `escape` (any length; empty or zero: none) is the direction of the escape candidates.
std::vector<DetourCandidate> detour_candidates(const RobotModel& model, const JointVec& qa, const JointVec& qb,
                                               int count, const JointVec& escape,
                                               const std::function<bool(const JointVec&)>& is_clear);

}  // namespace robotour
