// Comparing what the simulated arm painted with a preview of it, and driving its calibration as a
// user would, for the command-line round trips (tests/cli/test_cli_calibrate.cpp,
// test_cli_brush_battery.cpp):
//   touch_z, probe_script  where a hidden brush's tip touches the hidden paper (the sheet's centre
//                          at (230, 0), the paper at z −20 there), and the answers a user gives
//                          `calibrate probe --script` jogging onto it
//   ink_iou                the two images' ink (darker than 85 % of the second's bare paper),
//                          intersection over union
//   stroke_width_errors    per stroke of a program, the median along its centreline of (width
//                          on the paper − width on the preview), mm
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/robot/calibration.hpp"

namespace suiboku::test::paper_compare {

double touch_z(double x, double y, double tip, double tilt_x_deg, double tilt_y_deg);
std::string probe_script(double tip, double tilt_x_deg, double tilt_y_deg);

double ink_iou(const std::string& a_png, const std::string& b_png);
std::vector<double> stroke_width_errors(const std::string& paper_png,
                                        const std::string& preview_png,
                                        const std::string& program_json, const Calibration& c,
                                        double dpi);

struct WidthFigures {
  std::size_t strokes = 0, within = 0;  // within 0.5 mm
  double worst = 0.0, p90 = 0.0, mean = 0.0;
};
WidthFigures width_figures(const std::vector<double>& errors);

}  // namespace suiboku::test::paper_compare
