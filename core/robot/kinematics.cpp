#include "core/robot/kinematics.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace suiboku {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string outside(const char* name, double v, double lo, double hi) {
  std::ostringstream s;
  s << name << " = " << v << "° outside [" << lo << ", " << hi << "]";
  return s.str();
}

}  // namespace

Eigen::Vector3d forward_kinematics(const Joints& q, const ArmGeometry& arm) {
  const double rho =
      arm.rear_arm_mm * std::sin(q.j2 * kDeg) + arm.forearm_mm * std::cos(q.j3 * kDeg);
  const double r = rho + arm.tool_x_mm;
  return {r * std::cos(q.j1 * kDeg), r * std::sin(q.j1 * kDeg),
          arm.rear_arm_mm * std::cos(q.j2 * kDeg) - arm.forearm_mm * std::sin(q.j3 * kDeg) +
              arm.tool_z_mm};
}

std::string joint_limit_problem(const Joints& q, const JointLimits& l) {
  if (q.j1 < l.j1_min || q.j1 > l.j1_max) return outside("J1", q.j1, l.j1_min, l.j1_max);
  if (q.j2 < l.j2_min || q.j2 > l.j2_max) return outside("J2", q.j2, l.j2_min, l.j2_max);
  if (q.j3 < l.j3_min || q.j3 > l.j3_max) return outside("J3", q.j3, l.j3_min, l.j3_max);
  const double d = q.j3 - q.j2;
  if (d < l.j32_min || d > l.j32_max) return outside("J3 - J2", d, l.j32_min, l.j32_max);
  return "";
}

IkResult inverse_kinematics(const Eigen::Vector3d& p, const ArmGeometry& arm,
                            const JointLimits& limits) {
  IkResult out;
  if (!p.allFinite()) {
    out.problem = "target is not finite";
    return out;
  }
  const double l1 = arm.rear_arm_mm, l2 = arm.forearm_mm;
  Joints q;
  q.j1 = std::atan2(p.y(), p.x()) / kDeg;
  const double rho = std::hypot(p.x(), p.y()) - arm.tool_x_mm;
  const double h = p.z() - arm.tool_z_mm;
  const double d = std::hypot(rho, h);
  if (d > l1 + l2 || d < std::abs(l1 - l2) || d == 0.0) {
    std::ostringstream s;
    s << "out of reach (wrist distance " << d << " mm, reach " << std::abs(l1 - l2) << "–"
      << l1 + l2 << " mm)";
    out.problem = s.str();
    return out;
  }
  const double gamma =
      std::acos(std::clamp((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2), -1.0, 1.0));
  const double alpha = std::acos(std::clamp((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d), -1.0, 1.0));
  const double beta = std::atan2(h, rho);
  q.j2 = 90.0 - (beta + alpha) / kDeg;
  // γ is the interior elbow angle; J3 (forearm below horizontal) = 90° + J2 − γ. This matches a
  // real GetPose (reference §2.3: J = 86.72, 14.33, 59.56); the reference's J2 + γ − 90° reads γ
  // as the exterior angle.
  q.j3 = 90.0 + q.j2 - gamma / kDeg;
  out.problem = joint_limit_problem(q, limits);
  if (out.problem.empty()) out.joints = q;
  return out;
}

}  // namespace suiboku
