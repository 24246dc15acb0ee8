// Dobot Magician kinematics in the firmware's own frame (docs/dobot-magician.md):
// origin at the shoulder (J2) axis, x forward, y left, z up, millimetres and degrees; J2 is the
// rear arm's angle from vertical, J3 the forearm's absolute angle from horizontal (the double
// parallelogram keeps the flange vertical); the tool bias (SetEndEffectorParams) is added
// radially (x) and vertically (z).
//
//   forward:  ρ = L1 sin J2 + L2 cos J3;  x = (ρ + bx) cos J1;  y = (ρ + bx) sin J1;
//             z = L1 cos J2 − L2 sin J3 + bz
//   inverse:  the closed form of §2.4 (elbow-up, the only feasible branch; J3 = 90° + J2 − γ with
//             γ the interior elbow angle, checked against the reference's real GetPose), then the
//             joint limits and the J3 − J2 parallelogram coupling
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace suiboku {

struct ArmGeometry {
  double rear_arm_mm = 135.0;  // L1
  double forearm_mm = 147.0;   // L2
  double tool_x_mm = 0.0;      // bx (the project sets the bias explicitly at connect)
  double tool_z_mm = 0.0;      // bz
};

// Degrees. Defaults: the spec sheet's J2, J3 ranges, J1 as later manuals (±125°), and the
// parallelogram coupling J3 − J2 as arcor2 enforces it.
struct JointLimits {
  double j1_min = -125.0, j1_max = 125.0;
  double j2_min = 0.0, j2_max = 85.0;
  double j3_min = -10.0, j3_max = 95.0;
  double j32_min = -54.0, j32_max = 66.0;  // J3 − J2
};

struct Joints {
  double j1 = 0.0, j2 = 0.0, j3 = 0.0;
};

Eigen::Vector3d forward_kinematics(const Joints& q, const ArmGeometry& arm = {});

struct IkResult {
  std::optional<Joints> joints;
  std::string problem;  // why not, when there are no joints: "out of reach", "J2 limit", …
};
IkResult inverse_kinematics(const Eigen::Vector3d& target, const ArmGeometry& arm = {},
                            const JointLimits& limits = {});

// The problem with a joint configuration, or "" when it is within the limits.
std::string joint_limit_problem(const Joints& q, const JointLimits& limits);

}  // namespace suiboku
