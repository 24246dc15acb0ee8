#include "core/robot/kinematics.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/base/error.hpp"
#include "core/robot/descent_fit.hpp"

using namespace suiboku;

TEST(Kinematics, MatchesARealGetPose) {
  // docs/dobot-magician.md: a real Magician reported this pose and these joints
  // with a 70 mm tool bias.
  ArmGeometry arm;
  arm.tool_x_mm = 70.0;
  const Joints q{86.717674, 14.331169, 59.563831};
  const Eigen::Vector3d p = forward_kinematics(q, arm);
  EXPECT_NEAR(p.x(), 10.184884, 1e-3);
  EXPECT_NEAR(p.y(), 177.591187, 1e-3);
  EXPECT_NEAR(p.z(), 4.056442, 1e-3);
  const IkResult ik = inverse_kinematics(p, arm);
  ASSERT_TRUE(ik.joints) << ik.problem;
  EXPECT_NEAR(ik.joints->j1, q.j1, 1e-6);
  EXPECT_NEAR(ik.joints->j2, q.j2, 1e-6);
  EXPECT_NEAR(ik.joints->j3, q.j3, 1e-6);
}

TEST(Kinematics, InverseOfForwardIsTheIdentityOverTheWorkspace) {
  ArmGeometry arm;
  arm.tool_x_mm = 59.7;
  const JointLimits limits;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> j1(limits.j1_min, limits.j1_max),
      j2(limits.j2_min, limits.j2_max), j3(limits.j3_min, limits.j3_max);
  int tested = 0;
  while (tested < 2000) {
    const Joints q{j1(rng), j2(rng), j3(rng)};
    if (!joint_limit_problem(q, limits).empty()) continue;  // outside the coupling
    ++tested;
    const Eigen::Vector3d p = forward_kinematics(q, arm);
    const IkResult ik = inverse_kinematics(p, arm, limits);
    ASSERT_TRUE(ik.joints) << ik.problem;
    EXPECT_NEAR(ik.joints->j1, q.j1, 1e-6);
    EXPECT_NEAR(ik.joints->j2, q.j2, 1e-6);
    EXPECT_NEAR(ik.joints->j3, q.j3, 1e-6);
    EXPECT_LT((forward_kinematics(*ik.joints, arm) - p).norm(), 1e-9);
  }
}

TEST(Kinematics, UnreachableAndOutOfLimitTargetsAreRefusedWithAReason) {
  const IkResult far = inverse_kinematics({400.0, 0.0, 0.0});
  EXPECT_FALSE(far.joints);
  EXPECT_NE(far.problem.find("out of reach"), std::string::npos);
  const IkResult behind = inverse_kinematics({-150.0, -20.0, 0.0});  // J1 ≈ −172°
  EXPECT_FALSE(behind.joints);
  EXPECT_NE(behind.problem.find("J1"), std::string::npos);
  const IkResult low = inverse_kinematics({120.0, 0.0, -200.0});
  EXPECT_FALSE(low.joints);
  EXPECT_FALSE(inverse_kinematics({NAN, 0.0, 0.0}).joints);
}

TEST(DescentFit, ThePapersTableIGivesItsFit) {
  const DescentFit f = fit_descent(paper_descent_table());
  EXPECT_NEAR(f.w, 1.178, 5e-4);
  EXPECT_NEAR(f.b, -0.801, 5e-4);
  EXPECT_NEAR(f.r2, 0.957, 5e-4);
  EXPECT_DOUBLE_EQ(f.descent_for(10.0), f.w * 10.0 + f.b);
  EXPECT_THROW(fit_descent({{2.0, 3.0}}), Error);
  EXPECT_THROW(fit_descent({{2.0, 3.0}, {4.0, 3.0}}), Error);
}
