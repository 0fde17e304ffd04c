// BatchedKinematics (the optimisers' sampled plane rows) against forward_kinematics, the reference
// chain: every joint's world origin and axis and every guarded point, for the shipped arms and
// presets (URDF frames with general fixed rotations and axes, a tool with its flange as a guarded
// point), on random configurations including angles beyond ±π, and counts that are not a
// multiple of the batch.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "solvers/robot/batched_kinematics.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/shipped_arms.hpp"

using namespace robotour;

namespace {

// Rounding of a few chained 3×3 products on metre-sized arms, and the lane sincos (≤ 2 ulp).
constexpr double kAgreement = 1e-13;

void expect_agrees(const RobotModel& model, int count, unsigned seed) {
  SCOPED_TRACE(model.name + " count " + std::to_string(count));
  const BatchedKinematics batched(model);
  BatchedFrames frames;
  batched.resize(frames, count);
  ASSERT_EQ(frames.padded % BatchedKinematics::kBatch, 0);
  ASSERT_GE(frames.padded, count);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-4.0, 4.0);
  const int dof = model.dof();
  std::vector<std::vector<double>> q(dof, std::vector<double>(frames.padded, 0.0));
  for (int k = 0; k < count; ++k)
    for (int j = 0; j < dof; ++j) q[j][k] = angle(rng);
  batched.evaluate(q, frames);
  EXPECT_EQ(batched.guarded_count(), 1 + static_cast<int>(model.guarded_points.size()));
  for (int k = 0; k < count; ++k) {
    JointVec qk(dof);
    for (int j = 0; j < dof; ++j) qk[j] = q[j][k];
    RobotData data;
    const Vec3 tip = forward_kinematics(model, data, qk);
    for (int j = 0; j < dof; ++j) {
      EXPECT_LE((frames.origin_at(j, k) - data.world_origin[j]).norm(), kAgreement) << "joint " << j;
      EXPECT_LE((frames.axis_at(j, k) - data.world_rotation[j] * model.joints[j].axis).norm(), kAgreement)
          << "joint " << j;
    }
    EXPECT_LE((frames.point_at(0, k) - tip).norm(), kAgreement);
    const Mat3& flange = data.world_rotation[dof - 1];
    for (std::size_t p = 0; p < model.guarded_points.size(); ++p)
      EXPECT_LE((frames.point_at(static_cast<int>(p) + 1, k) - (data.world_origin[dof - 1] + flange * model.guarded_points[p]))
                    .norm(),
                kAgreement);
  }
}

}  // namespace

TEST(BatchedKinematics, AgreesWithTheReferenceChain) {
  RobotModel with_tool = make_puma560_6dof();
  with_tool.guarded_points.push_back(with_tool.tip);  // the flange, as robot.tool makes it
  with_tool.tip += Vec3(0.0, 0.0, 0.1);
  for (const RobotModel& m : {make_elbow3(), make_puma560(), make_puma560_6dof(), with_tool, shipped::load_irb120(),
                              shipped::load_ur5()})
    for (int count : {1, 8, 20, 37}) expect_agrees(m, count, 7u + count);
}

TEST(BatchedKinematics, RefusesInputsThatDoNotFit) {
  const RobotModel m = make_elbow3();
  const BatchedKinematics batched(m);
  BatchedFrames frames;
  batched.resize(frames, 20);
  std::vector<std::vector<double>> short_rows(3, std::vector<double>(10, 0.0));
  EXPECT_THROW(batched.evaluate(short_rows, frames), std::invalid_argument);
  std::vector<std::vector<double>> two_joints(2, std::vector<double>(frames.padded, 0.0));
  EXPECT_THROW(batched.evaluate(two_joints, frames), std::invalid_argument);
}
