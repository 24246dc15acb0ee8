#include "core/ink/ink_painting.hpp"

#include <gtest/gtest.h>

#include "core/ink/painting_svg.hpp"
#include "core/strokes/thickness.hpp"

#include <array>
#include <opencv2/imgproc.hpp>

using namespace suiboku;

namespace {

// A straight horizontal stroke across the image, 400 simulation pixels long, in the middle.
Stroke straight_stroke(StrokeStyle style = {}, Thickness t = {}) {
  Stroke s;
  s.id = 7;
  s.picked = true;
  for (int x = 100; x <= 500; ++x) s.shape.points.emplace_back(static_cast<float>(x), 300.0f);
  s.style = style;
  s.thickness = t;
  return s;
}

struct PaperSetup {
  PaintingOptions options;
  ImageToPaper to_paper;
  PaperSetup() {
    options.dpi = 127.0f;                                    // 5 px per mm
    to_paper = fit_image_to_paper(600, 600, options.paper);  // 180 mm over 600 px: 0.3 mm / px
  }
  float px_per_sim_px() const { return to_paper.scale_mm_per_px * options.dpi / 25.4f; }
};

// Darkness (0 paper … 1 ink) of the painting relative to the empty paper, per pixel.
cv::Mat darkness(const cv::Mat& painting, const cv::Mat& paper) {
  cv::Mat a, b;
  cv::cvtColor(painting, a, cv::COLOR_BGR2GRAY);
  cv::cvtColor(paper, b, cv::COLOR_BGR2GRAY);
  a.convertTo(a, CV_32F);
  b.convertTo(b, CV_32F);
  cv::Mat d = (b - a) / (b - 25.0f);
  return d;
}

}  // namespace

TEST(InkPainting, WidthAlongTheStrokeFollowsEquation3) {
  const PaperSetup s;
  const InkRenderer renderer(s.options);
  const BrushStroke b =
      make_brush_stroke(straight_stroke({InkStyle::NoutanThick, 7.0f / 12.0f, 3.0f}), s.to_paper);
  const cv::Mat paper = renderer.render({});
  const cv::Mat d = darkness(renderer.render({b}), paper);
  const std::vector<float> eq3 =
      stroke_thickness(static_cast<int>(b.centre_mm.size()), Thickness{});
  // Measured width at a sample: the column through it, ink above half the stroke's tone.
  const auto measured = [&](std::size_t i) {
    const Eigen::Vector2f c = b.centre_mm[i] * (s.options.dpi / 25.4f);
    const int x = static_cast<int>(c.x());
    float w = 0.0f;
    for (int y = 0; y < d.rows; ++y) w += std::clamp(d.at<float>(y, x) / b.tone[i], 0.0f, 1.0f);
    return w;
  };
  const std::size_t n = b.centre_mm.size();
  for (const std::size_t i : {n / 2, n / 4, n / 10, n - n / 10, std::size_t{8}, n - 9}) {
    const float expected = eq3[i] * s.px_per_sim_px();
    EXPECT_NEAR(measured(i), expected, 1.0f) << "sample " << i << " of " << n;
  }
  // The middle is t_max wide, the ends near t_min.
  EXPECT_NEAR(measured(n / 2 - 1), 25.0f * s.px_per_sim_px(), 1.0f);
}

TEST(InkPainting, NoutanDarkensWithDippedRatioAndDipTime) {
  const PaperSetup s;
  const InkRenderer renderer(s.options);
  const cv::Mat paper = renderer.render({});
  const auto mean_dark = [&](InkStyle ink, float lambda, float t_dip) {
    const BrushStroke b = make_brush_stroke(straight_stroke({ink, lambda, t_dip}), s.to_paper);
    const cv::Mat d = darkness(renderer.render({b}), paper);
    return cv::sum(d)[0];
  };
  for (const InkStyle ink :
       {InkStyle::NoutanGradient, InkStyle::NoutanThick, InkStyle::NoutanLight}) {
    double previous = -1.0;
    for (const float lambda : {2.0f / 12, 3.0f / 12, 4.0f / 12, 5.0f / 12, 6.0f / 12, 7.0f / 12}) {
      const double v = mean_dark(ink, lambda, 1.5f);
      EXPECT_GT(v, previous) << ink_style_name(ink) << " lambda " << lambda;
      previous = v;
    }
    previous = -1.0;
    for (const float t : {0.5f, 1.0f, 1.5f, 2.0f, 2.5f, 3.0f}) {
      const double v = mean_dark(ink, 4.0f / 12, t);
      EXPECT_GT(v, previous) << ink_style_name(ink) << " T_dip " << t;
      previous = v;
    }
  }
  // The gradient spends its thick ink: the start is darker than the end.
  const BrushStroke g =
      make_brush_stroke(straight_stroke({InkStyle::NoutanGradient, 0.5f, 2.0f}), s.to_paper);
  EXPECT_GT(g.tone.front(), g.tone.back() + 0.2f);
}

TEST(InkPainting, KasureCoverageFallsAlongTheStrokeAndFasterForSmallerLambda) {
  const PaperSetup s;
  const InkRenderer renderer(s.options);
  const cv::Mat paper = renderer.render({});
  // Coverage in four quarters of the stroke's length, as the share of its band that is inked.
  const auto quarters = [&](float lambda, float t_dip) {
    const Thickness even{12.0f, 12.0f};  // uniform width: coverage changes only by dryness
    const BrushStroke b =
        make_brush_stroke(straight_stroke({InkStyle::Kasure, lambda, t_dip}, even), s.to_paper);
    const cv::Mat d = darkness(renderer.render({b}), paper);
    const float k = s.options.dpi / 25.4f;
    const int x0 = static_cast<int>(b.centre_mm.front().x() * k),
              x1 = static_cast<int>(b.centre_mm.back().x() * k);
    const int yc = static_cast<int>(b.centre_mm.front().y() * k),
              half = static_cast<int>(0.4f * 12.0f * s.px_per_sim_px());
    std::array<double, 4> q{};
    for (int j = 0; j < 4; ++j) {
      const cv::Rect r(x0 + (x1 - x0) * j / 4, yc - half, (x1 - x0) / 4, 2 * half);
      q[static_cast<std::size_t>(j)] = cv::mean(d(r) > 0.5f)[0] / 255.0;
    }
    return q;
  };
  const auto wet = quarters(7.0f / 12, 3.0f), dry = quarters(2.0f / 12, 3.0f);
  for (std::size_t j = 1; j < 4; ++j) {
    EXPECT_LE(dry[j], dry[j - 1] + 1e-9) << "quarter " << j;
    EXPECT_LE(wet[j], wet[j - 1] + 1e-9) << "quarter " << j;
  }
  EXPECT_LT(dry[3], 0.5 * dry[0]);              // a dry brush breaks up visibly
  EXPECT_GT(wet[3], dry[3] + 0.2);              // a deep dip keeps painting
  EXPECT_GT(dry[0] - dry[3], wet[0] - wet[3]);  // smaller λ: coverage falls faster
  // λ matters more than T_dip (Fig. 17): the whole λ range moves the end coverage more than the
  // whole T_dip range.
  const auto short_dip = quarters(4.5f / 12, 0.5f), long_dip = quarters(4.5f / 12, 3.0f);
  EXPECT_GT(wet[3] - dry[3], long_dip[3] - short_dip[3]);
}

TEST(InkPainting, DeterministicAndResolutionIndependent) {
  const PaperSetup s;
  StrokeSet set;
  set.strokes = {straight_stroke(), straight_stroke({InkStyle::Kasure, 3.0f / 12, 1.0f})};
  set.strokes[1].id = 8;
  for (auto& p : set.strokes[1].shape.points) p.y() += 60.0f;
  const auto strokes = brush_strokes(set, s.to_paper);
  const cv::Mat a = render_painting(strokes, s.options), b = render_painting(strokes, s.options);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  // Half the dpi: the same painting, smaller (mean darkness of the ink area agrees).
  PaintingOptions half = s.options;
  half.dpi = 63.5f;
  const cv::Mat c = render_painting(strokes, half);
  EXPECT_EQ(c.cols * 2, a.cols);
  cv::Mat a_small;
  cv::resize(a, a_small, c.size(), 0, 0, cv::INTER_AREA);
  EXPECT_LT(cv::norm(a_small, c, cv::NORM_L1) / (c.total() * 3.0), 2.0);
}

TEST(PaintingSvg, MillimetreSizedWithOneElementPerStroke) {
  const PaperSetup s;
  StrokeSet set;
  set.strokes = {straight_stroke(), straight_stroke({InkStyle::Kasure, 3.0f / 12, 1.0f})};
  set.strokes[1].id = 9;
  set.strokes.push_back(straight_stroke());
  set.strokes.back().id = 10;
  set.strokes.back().picked = false;  // not painted
  const std::string svg = painting_to_svg(brush_strokes(set, s.to_paper), s.options);
  EXPECT_NE(svg.find("width=\"200.000mm\" height=\"200.000mm\" viewBox=\"0 0 200.000 200.000\""),
            std::string::npos);
  std::size_t paths = 0;
  for (std::size_t at = svg.find("<path id=\"stroke-"); at != std::string::npos;
       at = svg.find("<path id=\"stroke-", at + 1))
    ++paths;
  EXPECT_EQ(paths, 2u);
  EXPECT_NE(svg.find("id=\"stroke-7\""), std::string::npos);
  EXPECT_NE(svg.find("id=\"stroke-9\""), std::string::npos);
  EXPECT_EQ(svg.find("id=\"stroke-10\""), std::string::npos);
  EXPECT_NE(svg.find("id=\"centre-lines\" inkscape:groupmode=\"layer\""), std::string::npos);
  EXPECT_NE(svg.find("style=\"display:none\""), std::string::npos);
}
