#include "dobot/probe_session.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "core/base/error.hpp"
#include "core/robot/kinematics.hpp"

namespace suiboku::dobot {

void ProbeSession::go(const Eigen::Vector3d& target) {
  if (!inverse_kinematics(target, base_.arm, base_.limits).joints)
    throw Error("(" + std::to_string(target.x()) + ", " + std::to_string(target.y()) + ", " +
                std::to_string(target.z()) + ") is out of the arm's reach");
  client_.move_to(target);
}

void ProbeSession::step(int axis, double amount) {
  if (axis == 3) {  // the servo: a continuous jog long enough for the step at the default speed
    const double speed = 30.0;
    client_.jog(false, static_cast<std::uint8_t>(amount > 0 ? 7 : 8));
    std::this_thread::sleep_for(std::chrono::duration<double>(std::abs(amount) / speed));
    client_.jog(false, 0);
    return;
  }
  Eigen::Vector3d t = at();
  t[axis] += amount;
  go(t);
}

void ProbeSession::hold(int axis, bool plus, double seconds) {
  client_.jog(false, static_cast<std::uint8_t>(2 * axis + (plus ? 1 : 2)));
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  client_.jog(false, 0);
}

void ProbeSession::home() {
  client_.home({base_.paper.x_min, 0.0, base_.safe_height_mm});
}

Eigen::Vector3d ProbeSession::record(ProbeKind kind) {
  const Eigen::Vector3d p = at();
  switch (kind) {
    case ProbeKind::Corner:
      probes_.corners.push_back(p);
      break;
    case ProbeKind::Tip:
      probes_.tip = p;
      break;
    case ProbeKind::Light:
      probes_.light = p;
      break;
    case ProbeKind::Thick:
      probes_.thick = p;
      break;
  }
  return p;
}

ProbeReport ProbeSession::report() const {
  ProbeReport r;
  r.corners = probes_.corners.size();
  if (r.corners >= 3) r.plane = fit_probed_plane(probes_.corners);
  const Calibration c = calibration();
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  const Eigen::Vector2d centre(0.5 * (c.paper.x_min + c.paper.x_max),
                               0.5 * (c.paper.y_min + c.paper.y_max));
  r.tip_at_centre_z_mm = plane.z(centre);
  return r;
}

int probe_axis(const std::string& a) {
  if (a == "x") return 0;
  if (a == "y") return 1;
  if (a == "z") return 2;
  if (a == "r") return 3;
  throw Error("axis '" + a + "' must be x, y, z or r");
}

}  // namespace suiboku::dobot
