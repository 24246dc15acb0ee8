// The calibration test sheet (paper §VI.B, Table I): one straight stroke per descent below the
// calibrated touch plane — by default ten from 0.5 mm to the deepest allowed, each about 1.5 times
// the one before (fine near the tip, where a painting's thin tapers are, up to where the brush
// saturates; the paper's own 2 … 18 mm in 2 mm steps miss every width below the 2 mm stroke's and
// leave the planner to guess them) — four registration
// marks at known places, and the paper's test curve with six turning points — the layout, the
// program that paints it, and its description (JSON) for the measuring step
// (core/calibration/sheet_measure.hpp).
//
// Everything is in the sheet's paper millimetres (core/planning/robot_paper.hpp: u = y − y_min to
// the right, v = x − x_min down), the way the sheet is photographed: upright, its "top-left"
// mark at the photo's top left.
//   marks    discs about 4 mm plus a brush width across — a spiral at mark_descent_mm — 6 mm in
//            from each corner
//   strokes  two rows across the sheet, each stroke straight down (along v), stroke_mm long
//   curve    a sine of three periods (six turning points) across the bottom, at curve_descent_mm
// The description holds the calibration that painted it: its plane is the one the descents are
// measured from, and the measured fit belongs to it.
//
// The lag sheet (SheetOptions::lag; `calibrate sheet --lag`), painted once the widths
// are calibrated: the marks, the curve, and for each of three descents (4, 10, 16 mm) four straight
// strokes of lag_stroke_mm, +u, −u, +v and −v, each set down and lifted vertically. A descent's
// ±u strokes start back to back (1.5 mm either side of a centre) and run apart, as do its ±v
// strokes, so that the ends where each is lifted — the clean ends, which show how far the contact
// trails the handle — face bare paper; the set-down ends, under the droplet's tail, overlap. Its
// own sheet because it does not fit beside Table I's strokes: at 16 mm a Table I brush paints
// 14 mm wide, and the four 20 mm strokes with their tails take two 58 × 15 mm strips.
//   top band      the smallest descent's ±u (v = 6, between the top marks)
//   v = 18.5      the largest's ±u (centre u = 31.5), the middle one's ±u (u = 90.5)
//   columns       the middle one's ±v at u = 8, the smallest's at u = 60, the largest's at
//                 u = 111.5, all centred at v = 56 (the curve runs between u 16 and 104)
//   curve         at the smallest lag descent (not curve_descent_mm): pressed enough that the
//                 contact cuts its turns visibly, which measures how fast the hairs swing round
// Its program is painted as commanded: the calibration's brush lag is never compensated here.
//
// Inputs   a Calibration (its paper rectangle, touch plane and max_descent_mm) and SheetOptions
//          (descents, lengths; mm); a sheet description's JSON text
// Outputs  the CalibrationSheet in paper mm, the RobotProgram that paints it, its JSON
// Errors   Error when the paper is too small or a descent is out of range (layout), and naming the
//          file and the field (parse_sheet); the program is checked like any other
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/planning/robot_program.hpp"
#include "core/robot/calibration.hpp"

namespace suiboku {

struct SheetMark {
  std::string name;  // "top-left", "top-right", "bottom-right", "bottom-left"
  Eigen::Vector2d centre_mm = Eigen::Vector2d::Zero();
};

struct SheetStroke {
  double descent_mm = 0.0;
  Eigen::Vector2d from_mm = Eigen::Vector2d::Zero(), to_mm = Eigen::Vector2d::Zero();
};

struct SheetOptions {
  std::vector<double> descents_mm;  // empty: fine_descents(the calibration)
  double stroke_mm = 24.0;
  double mark_descent_mm = 1.0;  // the marks' spirals (shallow: a wide brush stays clear)
  double curve_descent_mm = 2.0;
  bool lag = false;  // the lag sheet instead (no width strokes)
  std::vector<double> lag_descents_mm{4, 10, 16};
  double lag_stroke_mm = 20.0;
};

struct CalibrationSheet {
  double width_mm = 0.0, height_mm = 0.0;  // the paper (u, v)
  std::vector<SheetMark> marks;
  std::vector<SheetStroke> strokes;      // the widths' (empty on a lag sheet)
  std::vector<SheetStroke> lag_strokes;  // the lag sheet's, by descent: +u, −u, +v, −v
  std::vector<Eigen::Vector2d> curve_mm;
  double mark_descent_mm = 0.0, curve_descent_mm = 0.0;
  Calibration calibration;  // the one that painted it
};

// Throws Error unless `paper` is large enough for the test sheet's layout (80 × 80 mm), naming
// what the paper spans: the calibration wizard asks as soon as the corners are probed.
void check_sheet_fits(const PaperRect& paper);

// Ten descents from 0.5 mm to the calibration's max_descent_mm, in a geometric progression,
// rounded to 0.05 mm.
std::vector<double> fine_descents(const Calibration& c);
// The paper's Table I: 2 to 18 mm in 2 mm steps.
std::vector<double> paper_table_descents();

// Throws Error when the paper is too small for the layout (under 80 × 80 mm; the lag sheet's under
// 120 × 100), a descent is not in (0, max_descent_mm] or there are not 2 … 10 of them (the lag
// sheet's: exactly 3, increasing).
CalibrationSheet layout_calibration_sheet(const Calibration& c, const SheetOptions& o = {});
// The motions that paint it (thick ink loaded before each stroke, the marks first), timed and
// checked like any program (core/planning/robot_program.hpp).
RobotProgram calibration_sheet_program(const CalibrationSheet& sheet);

std::string sheet_to_json(const CalibrationSheet& sheet);
// Throws Error naming the file and the field.
CalibrationSheet parse_sheet(const std::string& text, const std::string& source);

// Paper millimetres ↔ robot x, y on the sheet's calibration.
Eigen::Vector2d sheet_to_robot(const Eigen::Vector2d& paper_mm, const Calibration& c);

}  // namespace suiboku
