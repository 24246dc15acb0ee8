// The calibration's plots, for the person calibrating (suiboku-cli calibrate measure --plot,
// --marks; the GUI's sheet page): what the sheet measurement (core/calibration/sheet_measure.hpp)
// found, drawn with OpenCV.
//   fit_plot       measured (width, descent) points, the fitted line and the monotone table
//   lag_plot       measured (descent, lag) points and the fitted lag line
//   marks_overlay  the photo with the registration marks found and the sheet's outline
// All return CV_8UC3 images; none reads or writes a file.
#pragma once

#include <opencv2/core.hpp>

#include "core/calibration/sheet_measure.hpp"

namespace suiboku {

// The fit plot: the measured (width, descent) points, the fitted line, the monotone table, with
// w, b and R² written on it. CV_8UC3.
cv::Mat fit_plot(const SheetMeasurement& m, cv::Size size = {800, 600});
// The lag plot: the measured (descent, lag) points and the fitted line, written on it. CV_8UC3.
cv::Mat lag_plot(const SheetMeasurement& m, cv::Size size = {800, 600});
// The photo with the marks found drawn over it (and the sheet's outline). CV_8UC3.
cv::Mat marks_overlay(const cv::Mat& photo, const SheetMeasurement& m,
                      const CalibrationSheet& sheet);

}  // namespace suiboku
