// The probing step of the calibration: what the user found with the jogged arm — the
// paper's corners, the height where the tip touches the paper, the ink stones' surfaces — made
// into a calibration, or refused naming the probe.
//
//   corners    ≥ 3, the tip just touching the paper at each: a least-squares plane through them
//              (core/robot/calibration.hpp), its largest residual and tilt; refused when a corner
//              lies more than max_residual_mm off the plane of the others, or the plane tilts
//              more than max_tilt_deg. The paper rectangle is the corners' bounding box.
//   tip        optional: the tip stepped down until it touched, somewhere on the paper — the plane
//              is moved (not turned) to pass through it; refused more than max_tip_jump_mm away
//   light, thick  optional: the tip on each stone's ink surface, over its centre (radius kept)
// Everything else, and whatever was not probed, is the base calibration's. The result must pass
// parse_calibration's checks (every stone and corner within reach) or Error names the probe.
#pragma once

#include <optional>
#include <vector>

#include "core/robot/calibration.hpp"

namespace suiboku {

struct Probes {
  std::vector<Eigen::Vector3d> corners;
  std::optional<Eigen::Vector3d> tip, light, thick;
};

struct ProbeLimits {
  double max_residual_mm = 1.0;
  double max_tilt_deg = 5.0;
  double max_tip_jump_mm = 5.0;
};

struct ProbedPlane {
  PaperPlane plane;
  double max_residual_mm = 0.0;
  double tilt_deg = 0.0;
};

ProbedPlane fit_probed_plane(const std::vector<Eigen::Vector3d>& corners,
                             const ProbeLimits& limits = {});
// The rectangle the probed corners span (robot x, y): the calibration's paper.
PaperRect probed_paper_rect(const std::vector<Eigen::Vector3d>& corners);
Calibration calibration_from_probes(const Calibration& base, const Probes& probes,
                                    const ProbeLimits& limits = {});

}  // namespace suiboku
