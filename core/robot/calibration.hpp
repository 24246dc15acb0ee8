// The robot's calibration (paper §VI.B, §VII; docs/design.md "Data and defaults"): everything
// that ties the painting to one arm, one brush and one table, in the arm's firmware frame
// (core/robot/kinematics.hpp: millimetres, x forward, y left, z up from the shoulder axis).
//
//   descent_table   measured (descent, width) pairs → the fit h − h_tip = w·t + b (Table I)
//   monotone_table  optional: the measured widths made monotone (isotonic, plateaus collapsed);
//                   when present the planner interpolates it instead of using the fitted line
//   paper_probes    3–4 points (x, y, z) where the brush tip just touches the paper → the paper
//                   plane z = a·x + b·y + c (so a tilted table is followed; z there is h_tip)
//   paper           the drawable rectangle [x_min, x_max] × [y_min, y_max]
//   light, thick    the ink stones: centre, radius r, and the z where the tip touches the ink
//   safe_height     h_0: travel this far above the paper (and the ink) between strokes
//   brush_length    L_brush; a dip goes λ·L_brush into the ink
//   max_descent     the lowest allowed brush: this far below the paper plane
//   speeds          drawing 50–120 mm/s (default 80), travel, acceleration
//   brush_lag       optional: how far the pressed brush's contact trails the handle
//                   (core/robot/brush_lag.hpp), measured from the test sheet's straight strokes:
//                   a line (lag_mm, lag_per_mm) or a table of (descent, lag); the planner leads
//                   the handle by it. Absent: no lag (nothing compensated)
// Defaults (resources/calibration.json holds the same): the paper's Table I, a flat paper 20 mm
// below the shoulder, a 100 × 120 mm sheet in front of the arm, ink stones to its left.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/robot/brush_lag.hpp"
#include "core/robot/descent_fit.hpp"
#include "core/robot/kinematics.hpp"

namespace suiboku {

struct InkStone {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius_mm = 20.0;
  double surface_z_mm = 0.0;  // where the brush tip touches the ink
};

struct PaperRect {
  double x_min = 180.0, x_max = 280.0, y_min = -60.0, y_max = 60.0;
  bool contains(const Eigen::Vector2d& p, double tol = 1e-6) const {
    return p.x() >= x_min - tol && p.x() <= x_max + tol && p.y() >= y_min - tol &&
           p.y() <= y_max + tol;
  }
};

struct PaperPlane {
  double a = 0.0, b = 0.0, c = 0.0;
  double z(const Eigen::Vector2d& p) const { return a * p.x() + b * p.y() + c; }
};

struct Calibration {
  std::vector<DescentSample> descent_table = paper_descent_table();
  std::vector<DescentSample> monotone_table;  // empty: the planner uses the line
  std::vector<Eigen::Vector3d> paper_probes{
      {190.0, -50.0, -20.0}, {270.0, -50.0, -20.0}, {270.0, 50.0, -20.0}, {190.0, 50.0, -20.0}};
  PaperRect paper;
  ArmGeometry arm{135.0, 147.0, 59.7, 0.0};
  JointLimits limits;
  InkStone light{{205.0, 110.0}, 18.0, -15.0};
  InkStone thick{{255.0, 110.0}, 18.0, -15.0};
  double safe_height_mm = 25.0;
  double brush_length_mm = 36.0;
  double max_descent_mm = 18.0;
  double drawing_speed_mm_s = 80.0;
  double travel_speed_mm_s = 150.0;
  double acceleration_mm_s2 = 400.0;
  double margin_mm = 8.0;  // painting kept this far inside the paper rectangle
  BrushLag lag;            // none: the contact is taken to be under the handle
};

// Least squares through ≥ 3 probes that are not on one line; throws Error otherwise.
PaperPlane fit_paper_plane(const std::vector<Eigen::Vector3d>& probes);

// The calibration's width law (core/robot/descent_fit.hpp): its monotone table when there is one,
// the line fitted through descent_table otherwise; the planner and every preview paint by it.
WidthLaw width_law(const Calibration& c);

// Throws Error naming the file and the field.
Calibration parse_calibration(const std::string& text, const std::string& source);
Calibration load_calibration(const std::filesystem::path& path);
std::string calibration_to_json(const Calibration& c);

}  // namespace suiboku
