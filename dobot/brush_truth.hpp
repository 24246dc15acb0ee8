// The simulated arm's own truth: what a real brush, table and ink stones are, hidden
// from the planner, which knows only its calibration (core/robot/calibration.hpp). dobot-sim
// paints with this, so a calibration that is wrong shows on its paper.
//
//   width_table   the brush's true (descent, width) curve: descents strictly increasing, widths
//                 never decreasing; linear between entries, the first segment's slope below the
//                 first (never under zero width), constant above the last (a saturated brush)
//   paper         the true paper plane: z at the sheet's centre and its tilt about the robot's
//                 y axis (tilt_x_deg: z rises along x) and x axis (tilt_y_deg: z rises along y)
//   tip_mm        how far above the paper the tool point is when the hairs' tip touches it: the
//                 true touch plane is the paper plane raised by tip_mm
//   light, thick  the true ink stones (centre, radius, the z where the tip touches the ink)
//   lag           the bending brush: how far the contact — the centre of the footprint
//                 on the paper — trails the tool point on a straight run, per descent (a table,
//                 piecewise linear, constant beyond its ends, never below zero: the truth need
//                 not be the planner's line), how fast the hairs swing round (relax_ratio: the
//                 handle distance σ = relax_ratio · ℓ(δ) over which the trail settles, first
//                 order in the handle's arc length) and the droplet's tail (droplet_tail widths
//                 long, trailing from the contact away from the handle). dobot/sim_painter.hpp
//                 integrates it with its own code; without it the contact is under the tool
//                 point and the footprint is the renderer's cone before the first sample
// Without a brush file the truth is the calibration itself: Table I's fit inverted (linear, never
// saturating), the probed plane, the calibrated stones: the arm paints exactly as planned.
//
// File (JSON): {"suiboku_brush": 1, "width_table": [[descent_mm, width_mm], ...],
//   "tip_mm": 0, "paper": {"z_mm": -20, "tilt_x_deg": 0, "tilt_y_deg": 0},
//   "light": {"centre": [x, y], "radius_mm": r, "surface_z_mm": z}, "thick": {...},
//   "lag": {"table": [[descent_mm, lag_mm], ...], "relax_ratio": 1, "droplet_tail": 0.8}}
// Every field but width_table is optional (the calibration's value; no lag). In "lag" only the
// table is required: descents strictly increasing in [0, 60], lags in [0, 30] mm, at least one
// entry; relax_ratio in [0.05, 20] (default 1), droplet_tail in [0, 3] (default 0.8).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/robot/calibration.hpp"

namespace suiboku {

struct TrueLag {
  std::vector<std::pair<double, double>> table;  // (descent_mm, lag_mm); empty: no lag
  double relax_ratio = 1.0;
  double droplet_tail = 0.8;
  bool none() const { return table.empty(); }
  double lag_at(double descent_mm) const;  // 0 without a table
};

struct BrushTruth {
  std::vector<DescentSample> width_table;  // empty: `linear` inverted
  DescentFit linear;
  PaperPlane paper;     // the paper's surface
  double tip_mm = 0.0;  // touch plane = paper + tip_mm
  InkStone light, thick;
  TrueLag lag;

  // The line's width at `descent_mm` below the touch plane (0 above it).
  double width_at(double descent_mm) const;
  PaperPlane touch_plane() const { return {paper.a, paper.b, paper.c + tip_mm}; }
};

// The calibration taken as the truth.
BrushTruth truth_from_calibration(const Calibration& c);

// Throws Error naming the file and the field. `c` gives the defaults of the optional fields and
// the sheet whose centre paper.z_mm is at.
BrushTruth parse_brush_truth(const std::string& text, const std::string& source,
                             const Calibration& c);
BrushTruth load_brush_truth(const std::filesystem::path& path, const Calibration& c);
std::string brush_truth_to_json(const BrushTruth& t, const Calibration& c);

}  // namespace suiboku
