// The simulated arm's brush and paper: the tip's path as the simulated Dobot executed it
// (dobot/sim_engine.hpp's trace: each command's start and end position and time) turned into ink
// on the calibrated sheet with the same brush model as the planner (core/ink/brush_model.hpp) and
// the same renderer as the digital preview (core/ink/ink_painting.hpp).
//
//   - in an ink stone (tip below its surface, within its radius) the brush soaks ink at the depth
//     ratio λ = depth / L_brush for the time it stays;
//   - leaving the ink near the rim (≥ 0.8 r from the centre) scrapes the brush;
//   - on the paper (tip at or below the paper plane, inside the sheet) it paints a line whose
//     width is Table I's fit inverted: t = (descent − b) / w, at the brush's tone and dryness,
//     spending ink by the area painted.
// Given a BrushTruth (dobot/brush_truth.hpp) the stones, the touch plane and the width come
// from it instead of the calibration: the arm paints as its brush is, not as it was calibrated;
// the calibration still places the sheet.
// With the truth's lag (BrushTruth::lag) the brush bends: it paints at the contact, not
// under the tool point. The simulator integrates the trail with its own code (not the planner's
// core/robot/brush_lag.hpp), step by step as it walks the path, exactly over each step with the
// step's heading t̂ and the lag ℓ(δ) of its descent held:
//   L ← −ℓ t̂ + (L + ℓ t̂) · exp(−Δs / σ),  σ = relax_ratio · ℓ,  Δs the tool point's step on the
//   paper; L = 0 when the brush leaves the paper (and stays while it presses or lifts on the spot)
// and each sample carries its droplet tail (BrushStroke::tail_mm): droplet_tail widths long along
// L (along −t̂ while L is still zero; back-filled at the set-down, before the first step).
// The path is followed in steps of at most step_mm and step_s, straight between a command's end
// points and at uniform speed within it (the trapezoid changes when, not where).
//
//   paper: robot_paper_layout(calibration) (core/planning/robot_paper.hpp), strokes in its
//   millimetres
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/ink/brush_model.hpp"
#include "core/ink/brush_stroke.hpp"
#include "core/robot/calibration.hpp"
#include "core/robot/descent_fit.hpp"
#include "dobot/brush_truth.hpp"

namespace suiboku::dobot {

struct SimPainterOptions {
  InkOptions ink;
  double scrape_keep = 0.85;
  double step_mm = 0.2;
  double step_s = 0.01;
};

class SimPainter {
 public:
  explicit SimPainter(const Calibration& calibration, const SimPainterOptions& options = {});
  SimPainter(const Calibration& calibration, const BrushTruth& truth,
             const SimPainterOptions& options = {});
  // The tip moved from `from` to `to` between t0 and t1 (a dwell when they are equal).
  void move(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double t0, double t1);
  // Strokes on the paper so far (the one in progress included), in the order painted.
  std::vector<BrushStroke> strokes() const;
  const BrushState& brush() const { return brush_; }
  int scrapes() const { return scrapes_; }

 private:
  void step(const Eigen::Vector3d& p, double dt);
  void end_stroke();
  Eigen::Vector2d contact(const Eigen::Vector2d& xy, double descent);
  void add_tail(double width);
  Calibration c_;
  SimPainterOptions o_;
  BrushTruth truth_;
  PaperPlane plane_;  // where the tip touches the paper
  BrushModel model_;
  BrushState brush_;
  bool in_ink_ = false;
  Eigen::Vector2d ink_exit_centre_ = Eigen::Vector2d::Zero();
  double ink_radius_ = 0.0;
  int scrapes_ = 0;
  std::vector<BrushStroke> done_;
  BrushStroke current_;
  std::uint64_t next_id_ = 1;
  // The bending brush: the trail L = contact − tool point, and the heading of the last step.
  bool on_paper_ = false, heading_known_ = false;
  Eigen::Vector2d trail_ = Eigen::Vector2d::Zero(), last_xy_ = Eigen::Vector2d::Zero(),
                  heading_ = Eigen::Vector2d::Zero();
};

}  // namespace suiboku::dobot
