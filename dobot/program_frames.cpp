#include "dobot/program_frames.hpp"

#include <cmath>

namespace suiboku::dobot {

std::vector<QueuedFrame> queued_frames(const RobotProgram& program, const Calibration& c) {
  std::vector<QueuedFrame> out;
  const float a = static_cast<float>(c.acceleration_mm_s2);
  double ptp_speed = c.travel_speed_mm_s;
  for (std::size_t k = 0; k < program.motions.size(); ++k) {
    const Motion& m = program.motions[k];
    const float x = static_cast<float>(m.target.x()), y = static_cast<float>(m.target.y()),
                z = static_cast<float>(m.target.z());
    switch (m.kind) {
      case MotionKind::Draw:
        out.push_back({set_cp_cmd(true, x, y, z, static_cast<float>(m.speed_mm_s)), k});
        break;
      case MotionKind::Dwell:
        out.push_back(
            {set_wait_cmd(static_cast<std::uint32_t>(std::lround(m.duration_s * 1000.0))), k});
        break;
      default:
        if (m.speed_mm_s != ptp_speed) {
          const float v = static_cast<float>(m.speed_mm_s);
          out.push_back({set_ptp_coordinate_params(v, v, a, a, true), k});
          ptp_speed = m.speed_mm_s;
        }
        out.push_back({set_ptp_cmd(PtpMode::MovlXyz, x, y, z, 0.0f), k});
        break;
    }
  }
  return out;
}

}  // namespace suiboku::dobot
