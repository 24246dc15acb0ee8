// Measuring a photograph of the calibration sheet (paper §VI.B, Table I): the four
// registration marks found, the photo rectified by their homography onto the sheet's
// millimetres, each stroke's width measured at its widest part (twice the distance transform's
// largest value on the stroke's skeleton, in its middle), and the least-squares fit
// h − h_tip = w·t + b with R² (core/robot/descent_fit.hpp), its residuals, and a monotone
// (isotonic) table of the widths.
//
// The photo is taken roughly from above, the sheet upright (its "top-left" mark at the photo's
// top left). Refused, with Error naming the mark where there is one:
//   - a mark missing (covered, or no ink at all), cut off by the photo's edge, or blurred (its
//     edge wider than max_edge_mm from 10 % to 90 %);
//   - a perspective steeper than max_tilt_deg (the camera's tilt from the sheet's normal, from the
//     homography with the focal length it implies);
//   - a photo of another sheet: a stroke, or the curve, not where the description puts it.
//
// On a lag sheet (core/calibration/calibration_sheet.hpp) each straight stroke's lag: the
// contact trails the handle by ℓ, so the ink ends ℓ short of where the handle stopped, plus the
// footprint's half width: ℓ = (commanded end + w/2) − (ink end), along the stroke, w its width
// measured as above, the ink end where the level crosses the same threshold as the width's edges,
// run from the stroke's middle towards the end where it was lifted (the clean end: the set-down
// end is under the droplet's tail and the disc that grew while the brush pressed). Then the
// least-squares line ℓ = lag_mm + lag_per_mm · δ over all directions and descents, and its RMS
// residual. Then relax_ratio from the turning-point curve (painted at the smallest lag descent):
// its ink centreline (the middle of the ink across each column, every 0.5 mm of u, the first
// 12 mm — the set-down's teardrop — and the last 4 mm left out) against the planner's
// contact_path (core/robot/brush_lag.hpp) of the commanded curve for a grid of trails ℓ_c (0.5 to
// 1.5 times the line's at that descent) and ratios (0.25 to 4, log-spaced): the pair with the
// least RMS distance. Its ℓ_c is reported beside the line's (a check of the line there), the
// ratio stored. Where the curve cannot be read (under 20 columns of ink) the ratio stays 1.
//
//   photo  CV_8UC3 (BGR) or CV_8UC1, any size; the rectified sheet at px_per_mm
//
// Inputs   the photo (CV_8UC3 BGR or CV_8UC1, any size) and the CalibrationSheet it shows (mm);
//          MeasureOptions (px per mm, °, mm)
// Outputs  SheetMeasurement: marks (photo px), the homography sheet mm → photo px, the rectified
//          CV_8UC1 sheet, widths, fit and lags in mm; measured_calibration: a Calibration
// Errors   Error for each refusal above, an empty photo or widths that admit no descent fit;
//          fit_lag without samples; measured_calibration when under two strokes grow wider
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/calibration/calibration_sheet.hpp"
#include "core/robot/descent_fit.hpp"

namespace suiboku {

struct MeasureOptions {
  double px_per_mm = 20.0;  // the rectified sheet
  double max_tilt_deg = 25.0;
  double max_edge_mm = 0.8;
  double ink_share_expected = 0.6;  // of a stroke's centre line that must be ink
};

struct FoundMark {
  std::string name;
  cv::Point2d photo_px;
  double radius_mm = 0.0, edge_mm = 0.0;
};

struct StrokeMeasure {
  double descent_mm = 0.0, width_mm = 0.0;
  cv::Point2d widest_mm;  // where on the sheet
};

struct LagMeasure {
  double descent_mm = 0.0, width_mm = 0.0, lag_mm = 0.0;
  std::string direction;  // "+u", "-u", "+v", "-v" (or "other")
};

struct LagFit {
  double lag_mm = 0.0, lag_per_mm = 0.0, rms_mm = 0.0;
  double relax_ratio = 1.0;  // from the curve, or the planner's default 1
  bool relax_measured = false;
  double curve_lag_mm = 0.0, curve_rms_mm = 0.0;  // the curve's best trail, its RMS distance
  int curve_columns = 0;
};

struct SheetMeasurement {
  std::vector<FoundMark> marks;  // in the sheet's order
  cv::Matx33d sheet_to_photo;    // sheet mm → photo px
  double tilt_deg = 0.0;
  cv::Mat rectified;  // CV_8UC1, the sheet at px_per_mm
  std::vector<StrokeMeasure> strokes;
  DescentFit fit;
  std::vector<double> residuals_mm;     // descent − (w·t + b), per stroke
  std::vector<DescentSample> monotone;  // widths made non-decreasing in descent (pool adjacent)
  std::vector<LagMeasure> lags;         // a lag sheet's strokes, in its order
  LagFit lag;                           // their line (when there are any)
};

// The least-squares ℓ = lag_mm + lag_per_mm · δ (a flat line through the mean when all the
// descents are equal) and its RMS residual. Throws Error without samples.
LagFit fit_lag(const std::vector<LagMeasure>& lags);

SheetMeasurement measure_sheet(const cv::Mat& photo, const CalibrationSheet& sheet,
                               const MeasureOptions& options = {});

// The calibration that painted the sheet with what the photo measured: its descent_table the
// measured pairs that grow wider with the descent (a deeper stroke no wider than the one kept
// before it is dropped: the brush saturates there), its monotone_table the isotonic widths with
// their plateaus collapsed (core/robot/descent_fit.hpp), which the planner then paints by.
// Throws Error when fewer than two strokes grow wider with the descent. A lag sheet keeps the
// calibration's widths and gains the measured lag (Calibration::lag).
Calibration measured_calibration(const CalibrationSheet& sheet, const SheetMeasurement& m);

// Pool-adjacent-violators: the least-squares non-decreasing widths over increasing descents.
std::vector<DescentSample> monotone_widths(std::vector<DescentSample> samples);

// The camera's tilt from the plane's normal for a homography plane → photo (principal point at
// `centre`), from the focal length the homography implies; 0 for an affine one.
double homography_tilt_deg(const cv::Matx33d& plane_to_photo, const cv::Point2d& centre);

}  // namespace suiboku
