#include "core/pipeline/resplit.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"
#include "core/view/silhouette.hpp"

using namespace suiboku;

namespace {

// A zigzag and a wavy line on white paper, inside a square silhouette.
struct Drawing {
  cv::Mat image = cv::Mat(240, 320, CV_8UC1, cv::Scalar(255));
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  Drawing() {
    std::vector<cv::Point> zig;
    for (int i = 0; i <= 6; ++i) zig.emplace_back(30 + 40 * i, i % 2 ? 60 : 110);
    cv::polylines(image, zig, false, cv::Scalar(0), 2);
    std::vector<cv::Point> wave;
    for (int x = 30; x <= 290; x += 4)
      wave.emplace_back(x, 170 + static_cast<int>(20 * std::sin(x / 15.0)));
    cv::polylines(image, wave, false, cv::Scalar(0), 2);
    cv::rectangle(mask, {20, 40}, {300, 200}, cv::Scalar(255), cv::FILLED);
  }
};

Project project_at(const Drawing& d, const Vectorization& v, float mu) {
  Project p;
  p.camera.width = 320;
  p.camera.height = 240;
  p.options.vectorize.mu = mu;
  p.options.pick = DefaultPick::All;
  p.polylines = v.split(mu);
  p.strokes =
      make_strokes(p.polylines, classify_regions(p.polylines, d.mask, {}), DefaultPick::All);
  return p;
}

}  // namespace

TEST(Resplit, GivesThePolylinesOfTheNewMuAndAnEditToThem) {
  const Drawing d;
  const Vectorization v(d.image);
  const Project p = project_at(d, v, 400.0f);
  const Resplit r = resplit(p, v, d.mask, 40.0f);
  EXPECT_EQ(r.mu, 40.0f);
  EXPECT_EQ(r.polylines, painter_polylines(v, 40.0f, d.mask,
                                           paper_mm_per_px(p.camera, p.painting.paper), p.options)
                             .polylines);             // the painter's lines, as paint() makes them
  EXPECT_GT(r.polylines.size(), p.polylines.size());  // a smaller μ splits at more corners
  // Applied, the vectorized strokes are the new polylines, in order; nothing of `p` changed.
  StrokeSet s = p.strokes;
  apply(s, r.edit);
  ASSERT_EQ(s.strokes.size(), r.polylines.size());
  for (std::size_t i = 0; i < s.strokes.size(); ++i) EXPECT_EQ(s.strokes[i].shape, r.polylines[i]);
  revert(s, r.edit);
  EXPECT_TRUE(s == p.strokes);
}

TEST(Resplit, NewStrokesTakeTheProjectsDefaults) {
  const Drawing d;
  const Vectorization v(d.image);
  Project p = project_at(d, v, 400.0f);
  p.options.thickness = {6.0f, 18.0f};
  p.options.style = {InkStyle::Kasure, 3.0f / 12.0f, 2.0f};
  apply(p.strokes, edit_delete(p.strokes, {p.strokes.strokes.front().id}));
  const SplitDefaults defaults = split_defaults(p.options);
  EXPECT_EQ(defaults.pick, DefaultPick::All);
  EXPECT_EQ(defaults.thickness, p.options.thickness);
  EXPECT_EQ(defaults.style, p.options.style);
  const Resplit r = resplit(p, v, d.mask, 40.0f);
  // The deleted stroke's place gets new strokes with the project's defaults, picked (All).
  bool some_default = false;
  for (const auto& [at, stroke] : r.edit.inserted) {
    (void)at;
    if (stroke.thickness == p.options.thickness && stroke.style == p.options.style) {
      some_default = true;
      EXPECT_TRUE(stroke.picked);
    }
  }
  EXPECT_TRUE(some_default);
}

TEST(Resplit, RefusesAMaskOfAnotherSize) {
  const Drawing d;
  const Vectorization v(d.image);
  const Project p = project_at(d, v, 160.0f);
  EXPECT_THROW(resplit(p, v, cv::Mat(), 80.0f), Error);
  EXPECT_THROW(resplit(p, v, cv::Mat::zeros(100, 100, CV_8UC1), 80.0f), Error);
}
