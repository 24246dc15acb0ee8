#include "core/calibration/sheet_measure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/ink/phone_photo.hpp"
#include "core/planning/robot_paper.hpp"

using namespace suiboku;

namespace {

BrushStroke line_stroke(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width) {
  BrushStroke s;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.2)));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
    s.centre_mm.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    s.width_mm.push_back(static_cast<float>(width));
    s.tone.push_back(0.9f);
  }
  return s;
}

// The sheet painted with these widths (the marks 6 mm dabs, the curve 3 mm), drawn straight into
// brush strokes — not by the arm: the measuring alone is under test here.
cv::Mat painted_sheet(const CalibrationSheet& sheet, const std::vector<double>& widths,
                      float dpi = 300.0f) {
  std::vector<BrushStroke> strokes;
  for (const SheetMark& m : sheet.marks)
    strokes.push_back(line_stroke(m.centre_mm, m.centre_mm + Eigen::Vector2d(0, 0.2), 6.0));
  for (std::size_t i = 0; i < sheet.strokes.size(); ++i)
    strokes.push_back(line_stroke(sheet.strokes[i].from_mm, sheet.strokes[i].to_mm, widths[i]));
  for (std::size_t i = 1; i < sheet.curve_mm.size(); ++i)
    strokes.push_back(line_stroke(sheet.curve_mm[i - 1], sheet.curve_mm[i], 3.0));
  PaintingOptions po;
  po.paper = robot_paper_layout(sheet.calibration);
  po.dpi = dpi;
  return render_painting(strokes, po);
}

cv::Mat as_jpeg(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, 85});
  return cv::imdecode(bytes, cv::IMREAD_COLOR);
}

std::string refusal(const cv::Mat& photo, const CalibrationSheet& sheet) {
  try {
    measure_sheet(photo, sheet);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const std::vector<double> kWidths{3, 4, 5, 6.5, 10.5, 12, 13, 14, 14.5};  // Table I

// The paper's sheet: Table I's nine descents, which kWidths are the widths of.
CalibrationSheet paper_sheet() {
  SheetOptions o;
  o.descents_mm = paper_table_descents();
  return layout_calibration_sheet(Calibration{}, o);
}

}  // namespace

TEST(SheetMeasure, TableIsWidthsFromAPhoneShotGiveThePapersFit) {
  const CalibrationSheet sheet = paper_sheet();
  PhonePhotoOptions o;
  o.tilt_deg = 15.0;
  const cv::Mat photo = as_jpeg(phone_photo(painted_sheet(sheet, kWidths), o).image);
  const SheetMeasurement m = measure_sheet(photo, sheet);
  ASSERT_EQ(m.strokes.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_NEAR(m.strokes[i].width_mm, kWidths[i], 0.1) << "stroke " << i;
    std::printf("descent %4.1f mm: width %6.3f mm (painted %5.2f)\n", m.strokes[i].descent_mm,
                m.strokes[i].width_mm, kWidths[i]);
  }
  std::printf("w = %.4f, b = %.4f, R2 = %.4f, tilt %.2f deg\n", m.fit.w, m.fit.b, m.fit.r2,
              m.tilt_deg);
  EXPECT_NEAR(m.fit.w, 1.178, 0.01);
  EXPECT_NEAR(m.fit.b, -0.801, 0.05);
  EXPECT_NEAR(m.fit.r2, 0.957, 0.005);
  EXPECT_NEAR(m.tilt_deg, 15.0, 2.0);
  EXPECT_EQ(m.marks[0].name, "top-left");
}

TEST(SheetMeasure, RefusesBadPhotosNamingTheMark) {
  const CalibrationSheet sheet = paper_sheet();
  const cv::Mat paper = painted_sheet(sheet, kWidths);
  const double px_per_mm = 300.0 / 25.4;
  PhonePhotoOptions o;
  // A mark covered (painted over with paper).
  cv::Mat covered = paper.clone();
  const Eigen::Vector2d tr = sheet.marks[1].centre_mm * px_per_mm;
  cv::circle(covered, cv::Point(int(tr.x()), int(tr.y())), int(6 * px_per_mm),
             cv::Scalar(228, 240, 246), cv::FILLED);
  const std::string covered_why = refusal(phone_photo(covered, o).image, sheet);
  EXPECT_NE(covered_why.find("the top-right registration mark is not found"), std::string::npos)
      << covered_why;
  // Blurred.
  PhonePhotoOptions blurred = o;
  blurred.blur_px = 12.0;
  const std::string blurred_why = refusal(phone_photo(paper, blurred).image, sheet);
  bool named = false;  // "the top-left registration mark is blurred", or another corner's
  for (const char* place : {"top-left", "top-right", "bottom-right", "bottom-left"})
    named = named || blurred_why.find(std::string("the ") + place +
                                      " registration mark is blurred") != std::string::npos;
  EXPECT_TRUE(named) << blurred_why;
  // 40° perspective.
  PhonePhotoOptions steep = o;
  steep.tilt_deg = 40.0;
  const std::string steep_why = refusal(phone_photo(paper, steep).image, sheet);
  EXPECT_NE(steep_why.find("off straight above"), std::string::npos) << steep_why;
  EXPECT_NE(steep_why.find("the top-left, top-right, bottom-right and bottom-left marks"),
            std::string::npos)
      << steep_why;
  // Blank.
  const cv::Mat blank(1500, 2000, CV_8UC3, cv::Scalar(230, 235, 240));
  const std::string blank_why = refusal(blank, sheet);
  EXPECT_NE(blank_why.find("the top-left, top-right, bottom-right and bottom-left registration "
                           "marks are not found"),
            std::string::npos)
      << blank_why;
  // Cut off: the photo's left part only.
  const cv::Mat photo = phone_photo(paper, o).image;
  const cv::Mat cut = photo(cv::Rect(0, 0, photo.cols / 2 + 500, photo.rows)).clone();
  const std::string why = refusal(cut(cv::Rect(0, 0, cut.cols, cut.rows / 2 + 350)).clone(), sheet);
  EXPECT_TRUE(why.find("the bottom-right registration mark") != std::string::npos ||
              why.find("the bottom-left registration mark") != std::string::npos ||
              why.find("bottom-right and bottom-left registration marks") != std::string::npos)
      << why;
  // Another sheet: five descents where this one has nine.
  SheetOptions five;
  five.descents_mm = {2, 6, 10, 14, 18};
  const CalibrationSheet other = layout_calibration_sheet(Calibration{}, five);
  const cv::Mat other_photo = phone_photo(painted_sheet(other, {3, 5, 10.5, 13, 14.5}), o).image;
  EXPECT_NE(refusal(other_photo, sheet).find("another sheet"), std::string::npos);
}

TEST(SheetMeasure, MonotoneTableAndTiltOfAFlatView) {
  const auto t = monotone_widths({{2, 3}, {4, 5}, {6, 4}, {8, 7}});
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t[1].width_mm, 4.5);
  EXPECT_DOUBLE_EQ(t[2].width_mm, 4.5);
  EXPECT_DOUBLE_EQ(t[3].width_mm, 7.0);
  EXPECT_NEAR(homography_tilt_deg(cv::Matx33d(10, 1, 5, -1, 10, 7, 0, 0, 1), {0, 0}), 0.0, 1e-9);
}

TEST(SheetMeasure, TheMeasuredCalibrationKeepsTheGrowingPairsAndTheCollapsedMonotoneTable) {
  const CalibrationSheet sheet = paper_sheet();
  SheetMeasurement m;
  const double widths[5] = {2.0, 4.0, 3.0, 6.0, 6.0};  // a dip at 6 mm, saturated at 8 and 10
  for (int i = 0; i < 5; ++i) m.strokes.push_back({2.0 + 2.0 * i, widths[i], {}});
  std::vector<DescentSample> samples;
  for (const StrokeMeasure& s : m.strokes) samples.push_back({s.descent_mm, s.width_mm});
  m.monotone = monotone_widths(samples);
  const Calibration c = measured_calibration(sheet, m);
  // descent_table: the pairs that grow wider (6 mm and 10 mm dropped).
  ASSERT_EQ(c.descent_table.size(), 3u);
  EXPECT_EQ(c.descent_table[2].descent_mm, 8.0);
  // monotone_table: 2 → 2, {4, 6} pooled to 3.5 at 5 mm, {8, 10} at 6 mm at 9 mm.
  ASSERT_EQ(c.monotone_table.size(), 3u);
  EXPECT_DOUBLE_EQ(c.monotone_table[1].descent_mm, 5.0);
  EXPECT_DOUBLE_EQ(c.monotone_table[1].width_mm, 3.5);
  EXPECT_DOUBLE_EQ(c.monotone_table[2].descent_mm, 9.0);
  EXPECT_EQ(calibration_to_json(parse_calibration(calibration_to_json(c), "c.json")),
            calibration_to_json(c));
  SheetMeasurement flat;
  flat.strokes = {{2.0, 3.0, {}}, {4.0, 3.0, {}}};
  flat.monotone = {{2.0, 3.0}, {4.0, 3.0}};
  EXPECT_THROW(measured_calibration(sheet, flat), Error);
}

TEST(SheetMeasure, ALagSheetsStrokesEndTheirLagShortOfTheHandle) {
  SheetOptions so;
  so.lag = true;
  const CalibrationSheet sheet = layout_calibration_sheet(Calibration{}, so);
  // Painted straight into brush strokes: each stroke's ink centre ends ℓ short of its commanded
  // end, ℓ = 0.5, 1.5 and 3 mm at the three descents, 4, 10.5 and 14 mm wide (Table I's).
  const double lag[3] = {0.5, 1.5, 3.0}, width[3] = {4.0, 10.5, 14.0};
  std::vector<BrushStroke> strokes;
  for (const SheetMark& m : sheet.marks)
    strokes.push_back(line_stroke(m.centre_mm, m.centre_mm + Eigen::Vector2d(0, 0.2), 6.0));
  for (std::size_t i = 0; i < sheet.lag_strokes.size(); ++i) {
    const SheetStroke& st = sheet.lag_strokes[i];
    const Eigen::Vector2d d = (st.to_mm - st.from_mm).normalized();
    strokes.push_back(line_stroke(st.from_mm, st.to_mm - lag[i / 4] * d, width[i / 4]));
  }
  for (std::size_t i = 1; i < sheet.curve_mm.size(); ++i)
    strokes.push_back(line_stroke(sheet.curve_mm[i - 1], sheet.curve_mm[i], 3.0));
  PaintingOptions po;
  po.paper = robot_paper_layout(sheet.calibration);
  po.dpi = 300.0f;
  PhonePhotoOptions o;
  o.tilt_deg = 10.0;
  const cv::Mat photo = as_jpeg(phone_photo(render_painting(strokes, po), o).image);
  const SheetMeasurement m = measure_sheet(photo, sheet);
  EXPECT_TRUE(m.strokes.empty());
  ASSERT_EQ(m.lags.size(), 12u);
  const char* dirs[4] = {"+u", "-u", "+v", "-v"};
  for (std::size_t i = 0; i < 12; ++i) {
    std::printf("descent %4.1f %s: width %6.3f lag %6.3f mm (painted %4.1f, %4.1f)\n",
                m.lags[i].descent_mm, m.lags[i].direction.c_str(), m.lags[i].width_mm,
                m.lags[i].lag_mm, width[i / 4], lag[i / 4]);
    EXPECT_EQ(m.lags[i].direction, dirs[i % 4]);
    EXPECT_NEAR(m.lags[i].width_mm, width[i / 4], 0.15) << i;
    EXPECT_NEAR(m.lags[i].lag_mm, lag[i / 4], 0.15) << i;
  }
  // The least-squares line through (4, 0.5), (10, 1.5), (16, 3), four times each: slope
  // 15/72 = 0.208, intercept 5/3 − 10 · 15/72 = −0.417, RMS residual 0.118 (the points bend).
  EXPECT_NEAR(m.lag.lag_per_mm, 0.2083, 0.02);
  EXPECT_NEAR(m.lag.lag_mm, -0.417, 0.15);
  EXPECT_NEAR(m.lag.rms_mm, 0.118, 0.05);
  // The calibration keeps the widths it had and gains the line.
  const Calibration c = measured_calibration(sheet, m);
  EXPECT_EQ(c.descent_table.size(), sheet.calibration.descent_table.size());
  EXPECT_NEAR(c.lag.lag_mm, m.lag.lag_mm, 1e-12);
  EXPECT_NEAR(c.lag.lag_at(10.0), m.lag.lag_mm + 10.0 * m.lag.lag_per_mm, 1e-9);
}
