#include "environments/robot_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace oabench {
namespace {

constexpr double kPi = std::numbers::pi;

bool IsRotation(const Eigen::Matrix3d& R) {
  return (R.transpose() * R).isIdentity(1e-9) && std::abs(R.determinant() - 1.0) < 1e-9;
}

TEST(RobotMotion, LevelPoseHasAHorizontalLeftAxis) {
  const RobotPose pose = MakeLevelPose({1, 2, 3}, {1, 1, 1});
  EXPECT_TRUE(IsRotation(pose.R_WR));
  EXPECT_NEAR(pose.R_WR.col(1).z(), 0.0, 1e-12);
  EXPECT_GT(pose.R_WR.col(2).z(), 0.0) << "e_z points up";
  EXPECT_TRUE(pose.heading_W().isApprox(Eigen::Vector3d(1, 1, 1).normalized()));
}

TEST(RobotMotion, VerticalHeadingKeepsTheHintAsLeft) {
  const RobotPose pose = MakeLevelPose({0, 0, 0}, {0, 0, 1}, {0, 1, 0});
  EXPECT_TRUE(IsRotation(pose.R_WR));
  EXPECT_TRUE(pose.R_WR.col(1).isApprox(Eigen::Vector3d::UnitY()));
}

TEST(RobotMotion, TranslatesAlongTheHeading) {
  MotionCommand command;
  command.speed_mps = 0.3;
  const RobotPose start = MakeLevelPose({0, 0, 1}, {1, 0, 0});
  const RobotPose next =
      AdvancePose(start, command, Eigen::Vector3d::UnitX(), MotionLawKind::kHeading, 0.5);
  EXPECT_TRUE(next.position_W.isApprox(Eigen::Vector3d(0.15, 0, 1)));
}

TEST(RobotMotion, TurnsTowardTheDirectionWithoutOvershoot) {
  MotionCommand command;
  command.turn_rate_radps = 0.7;
  command.turn_axis_R = Eigen::Vector3d::UnitZ();
  const RobotPose start = MakeLevelPose({0, 0, 0}, {1, 0, 0});
  const Eigen::Vector3d left = Eigen::Vector3d::UnitY();
  RobotPose pose = AdvancePose(start, command, left, MotionLawKind::kHeading, 1.0);
  EXPECT_NEAR(std::atan2(pose.heading_W().y(), pose.heading_W().x()), 0.7, 1e-9);
  for (int k = 0; k < 10; ++k)
    pose = AdvancePose(pose, command, left, MotionLawKind::kHeading, 1.0);
  EXPECT_TRUE(pose.heading_W().isApprox(left)) << "stops at the desired direction";
}

TEST(RobotMotion, TurnsTowardADirectionStraightBehind) {
  MotionCommand command;
  command.turn_rate_radps = 0.7;
  command.turn_axis_R = Eigen::Vector3d::UnitZ();
  RobotPose pose = MakeLevelPose({0, 0, 0}, {1, 0, 0});
  const Eigen::Vector3d behind = -Eigen::Vector3d::UnitX();
  for (int k = 0; k < 5; ++k)
    pose = AdvancePose(pose, command, behind, MotionLawKind::kHeading, 1.0);
  EXPECT_TRUE(pose.heading_W().isApprox(behind));
  EXPECT_TRUE(IsRotation(pose.R_WR));
}

TEST(RobotMotion, ClimbsTowardADirectionAbove) {
  MotionCommand command;
  command.turn_rate_radps = kPi / 4;
  command.turn_axis_R = -Eigen::Vector3d::UnitY();
  RobotPose pose = MakeLevelPose({0, 0, 0}, {1, 0, 0});
  pose = AdvancePose(pose, command, Eigen::Vector3d::UnitZ(), MotionLawKind::kHeading, 1.0);
  EXPECT_NEAR(pose.heading_W().z(), std::sin(kPi / 4), 1e-9);
  EXPECT_TRUE(IsRotation(pose.R_WR));
}

// Thesis 3.4 and 4.1: the robot is holonomic; it translates along u_sol while w turns its front
// toward u_sol (docs/orm3d-method.md section 5).
TEST(RobotMotion, Thesis_Section3_4_TranslatesAlongTheDirectionWhileTheFrontTurns) {
  MotionCommand command;
  command.speed_mps = 0.2;
  command.turn_rate_radps = 0.35;
  command.turn_axis_R = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d left_ahead = Eigen::Vector3d(1, 1, 0).normalized();
  const RobotPose next = AdvancePose(MakeLevelPose({0, 0, 1}, {1, 0, 0}), command, left_ahead,
                                     MotionLawKind::kThesis, 1.0);
  EXPECT_TRUE(next.position_W.isApprox(Eigen::Vector3d(0, 0, 1) + 0.2 * left_ahead))
      << "a straight chord along the chosen direction, not an arc along the heading";
  EXPECT_NEAR(std::atan2(next.heading_W().y(), next.heading_W().x()), 0.35, 1e-9)
      << "the front turns at w, without overshooting u_sol";
  EXPECT_TRUE(IsRotation(next.R_WR));
}

TEST(RobotMotion, IdealHolonomicMovesAlongTheDirectionAtOnce) {
  MotionCommand command;
  command.speed_mps = 0.2;
  const Eigen::Vector3d back_down = Eigen::Vector3d(-1, 0, -1).normalized();
  const RobotPose next = AdvancePose(MakeLevelPose({0, 0, 0}, {1, 0, 0}), command, back_down,
                                     MotionLawKind::kIdealHolonomic, 1.0);
  EXPECT_TRUE(next.position_W.isApprox(0.2 * back_down));
  EXPECT_TRUE(next.heading_W().isApprox(back_down));
}

}  // namespace
}  // namespace oabench
