#include "core/ink/paper.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"

using namespace suiboku;

TEST(Paper, TheImageFitsInsideTheMarginsCentred) {
  const PaperLayout paper{200.0f, 200.0f, 10.0f};
  const ImageToPaper m = fit_image_to_paper(1000, 500, paper);
  EXPECT_FLOAT_EQ(m.scale_mm_per_px, 180.0f / 1000.0f);  // the width limits
  // Corners by hand: 180 × 90 mm, centred on the 200 mm sheet.
  EXPECT_TRUE(m.map({0, 0}).isApprox(Eigen::Vector2f(10, 55)));
  EXPECT_TRUE(m.map({1000, 500}).isApprox(Eigen::Vector2f(190, 145)));
  const ImageToPaper tall = fit_image_to_paper(100, 400, paper);
  EXPECT_FLOAT_EQ(tall.scale_mm_per_px, 180.0f / 400.0f);
  EXPECT_NEAR(tall.map({50, 200}).x(), 100.0f, 1e-4f);  // the centre stays the centre
  EXPECT_NEAR(tall.map({50, 200}).y(), 100.0f, 1e-4f);
}

TEST(Paper, RefusesAnEmptyImageAndMarginsThatLeaveNoRoom) {
  EXPECT_THROW(fit_image_to_paper(0, 10, {}), Error);
  EXPECT_THROW(fit_image_to_paper(10, 10, PaperLayout{100.0f, 100.0f, 50.0f}), Error);
}

TEST(Paper, PixelsFollowTheDpi) {
  const PaperLayout a4{210.0f, 297.0f, 10.0f};
  const cv::Size s = paper_pixels(a4, 254.0f);  // 10 px per mm
  EXPECT_NEAR(s.width, 2100, 1);
  EXPECT_NEAR(s.height, 2970, 1);
}

TEST(Paper, TheTextureIsSeededAndTheSameAtEveryDpi) {
  const PaperLayout paper{60.0f, 40.0f, 5.0f};
  const cv::Mat a = rice_paper_texture(paper, 100.0f, 3), b = rice_paper_texture(paper, 100.0f, 3);
  ASSERT_EQ(a.type(), CV_32FC1);
  EXPECT_EQ(a.size(), paper_pixels(paper, 100.0f));
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, rice_paper_texture(paper, 100.0f, 4), cv::NORM_INF), 0.0);
  const double mean = cv::mean(a)[0];
  EXPECT_NEAR(mean, 1.0, 0.1);  // brightness factors around 1
  // At twice the dpi, the same paper averaged back down.
  cv::Mat fine = rice_paper_texture(paper, 200.0f, 3), down;
  cv::resize(fine, down, a.size(), 0, 0, cv::INTER_AREA);
  EXPECT_LT(cv::mean(cv::abs(down - a))[0], 0.03);
}
