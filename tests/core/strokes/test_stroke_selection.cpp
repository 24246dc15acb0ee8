#include "core/strokes/stroke_selection.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/strokes/painter_statistics.hpp"

using namespace suiboku;

namespace {

constexpr float kMmPerPx = 0.2f;

Stroke line_stroke(Eigen::Vector2f a, Eigen::Vector2f b, Region region, float salience) {
  Stroke s;
  const int n = static_cast<int>(std::ceil((b - a).norm()));
  for (int i = 0; i <= n; ++i) s.shape.points.push_back(a + (static_cast<float>(i) / n) * (b - a));
  s.region = region;
  s.salience = salience;
  return s;
}

// An outline square and many inner lines of random length, strength and place, some of them
// doubling each other.
StrokeSet crowded_set() {
  StrokeSet set;
  const auto add = [&](Stroke s) {
    s.id = set.next_id++;
    set.strokes.push_back(std::move(s));
  };
  add(line_stroke({50, 50}, {950, 50}, Region::Outside, 1.0f));
  add(line_stroke({950, 50}, {950, 950}, Region::Outside, 1.0f));
  add(line_stroke({950, 950}, {50, 950}, Region::Outside, 1.0f));
  add(line_stroke({50, 950}, {50, 50}, Region::Outside, 1.0f));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(100, 900), len(10, 400), str(0.1f, 1.0f);
  for (int i = 0; i < 120; ++i) {
    const Eigen::Vector2f a(pos(rng), pos(rng));
    const Eigen::Vector2f b = a + Eigen::Vector2f(len(rng), 0.25f * len(rng));
    add(line_stroke(a, b, Region::Inside, str(rng)));
    if (i % 5 == 0)  // a double 1 mm away
      add(line_stroke(a + Eigen::Vector2f(0, 5), b + Eigen::Vector2f(0, 5), Region::Inside,
                      str(rng)));
  }
  return set;
}

std::vector<bool> picks(const StrokeSet& set) {
  std::vector<bool> p;
  for (const Stroke& s : set.strokes) p.push_back(s.picked);
  return p;
}

}  // namespace

TEST(StrokeSelection, DetailZeroPicksExactlyTheOutsideStrokes) {
  StrokeSet set = crowded_set();
  for (Stroke& s : set.strokes) s.picked = true;
  SelectionOptions o;
  o.detail = 0.0f;
  select_strokes(set, kMmPerPx, o);
  for (const Stroke& s : set.strokes) EXPECT_EQ(s.picked, s.region == Region::Outside);
}

TEST(StrokeSelection, RaisingTheDetailNeverUnpicksAStroke) {
  StrokeSet set = crowded_set();
  std::vector<bool> before(set.strokes.size(), false);
  std::size_t grew = 0;
  for (int k = 0; k <= 20; ++k) {
    SelectionOptions o;
    o.detail = static_cast<float>(k) / 20.0f;
    select_strokes(set, kMmPerPx, o);
    const std::vector<bool> now = picks(set);
    for (std::size_t i = 0; i < now.size(); ++i)
      EXPECT_TRUE(now[i] || !before[i]) << "stroke " << i << " unpicked at detail " << o.detail;
    grew +=
        std::count(now.begin(), now.end(), true) > std::count(before.begin(), before.end(), true);
    before = now;
  }
  EXPECT_GT(grew, 5u);  // the detail does add strokes along the way
}

TEST(StrokeSelection, NoTwoPickedStrokesRunSideBySide) {
  for (const float detail : {0.25f, 0.5f, 1.0f}) {
    StrokeSet set = crowded_set();
    SelectionOptions o;
    o.detail = detail;
    select_strokes(set, kMmPerPx, o);
    const PainterStatistics st = painter_statistics(set, kMmPerPx);
    EXPECT_GT(st.inside, 0u) << detail;
    EXPECT_EQ(st.side_by_side_pairs, 0u) << detail;
  }
}

TEST(StrokeSelection, LongStrongLinesComeFirstAndDotsNever) {
  StrokeSet set;
  set.strokes = {line_stroke({0, 0}, {300, 0}, Region::Inside, 1.0f),      // 60 mm, full
                 line_stroke({0, 100}, {300, 100}, Region::Inside, 0.3f),  // 60 mm, faint
                 line_stroke({0, 200}, {40, 200}, Region::Inside, 1.0f)};  // 8 mm: a dot
  for (std::size_t i = 0; i < set.strokes.size(); ++i) set.strokes[i].id = i + 1;
  EXPECT_FLOAT_EQ(selection_score(set.strokes[0], kMmPerPx), 60.0f);
  EXPECT_NEAR(selection_score(set.strokes[1], kMmPerPx), 60.0f * 0.09f, 1e-3);
  EXPECT_EQ(selection_score(set.strokes[2], kMmPerPx), 0.0f);
  SelectionOptions o;
  o.detail = 0.3f;  // S = 60^0.7 · 5^0.3 ≈ 28: the full line only
  select_strokes(set, kMmPerPx, o);
  EXPECT_EQ(picks(set), (std::vector<bool>{true, false, false}));
  o.detail = 1.0f;  // S = 5: the faint line (5.4) too, the dot never
  select_strokes(set, kMmPerPx, o);
  EXPECT_EQ(picks(set), (std::vector<bool>{true, true, false}));
}

// A sparse drawing: no inner line reaches S(0.5) = 17, but the default detail still shows the
// drawing's three best lines clear of the others (the floor, 0.5 · 6); the double, the faint
// line under S(1) = 5 and the dot never.
TEST(StrokeSelection, ASparseDrawingKeepsItsBestLinesAtTheDefaultDetail) {
  StrokeSet set;
  set.strokes = {line_stroke({100, 100}, {900, 100}, Region::Outside, 1.0f),
                 line_stroke({200, 300}, {270, 300}, Region::Inside, 1.0f),   // 14 mm: 14
                 line_stroke({200, 400}, {260, 400}, Region::Inside, 0.95f),  // 12 mm: 10.8
                 line_stroke({200, 500}, {275, 500}, Region::Inside, 0.8f),   // 15 mm: 9.6
                 line_stroke({200, 305}, {268, 305}, Region::Inside, 1.0f),   // the 14's double
                 line_stroke({200, 600}, {300, 600}, Region::Inside, 0.4f),   // 20 mm: 3.2
                 line_stroke({200, 700}, {240, 700}, Region::Inside, 1.0f)};  // 8 mm: a dot
  for (std::size_t i = 0; i < set.strokes.size(); ++i) set.strokes[i].id = i + 1;
  SelectionOptions o;
  select_strokes(set, kMmPerPx, o);  // detail 0.5: S ≈ 17, the floor 3
  EXPECT_EQ(picks(set), (std::vector<bool>{true, true, true, true, false, false, false}));
  o.detail = 0.25f;  // S ≈ 32, the floor 1: the best line only
  select_strokes(set, kMmPerPx, o);
  EXPECT_EQ(picks(set), (std::vector<bool>{true, true, false, false, false, false, false}));
  o.detail = 1.0f;  // S = 5: the same three; the faint line stays under it
  select_strokes(set, kMmPerPx, o);
  EXPECT_EQ(picks(set), (std::vector<bool>{true, true, true, true, false, false, false}));
  o.detail = 0.5f;
  o.floor_inside = 0;  // without the floor, nothing reaches S(0.5)
  select_strokes(set, kMmPerPx, o);
  EXPECT_EQ(picks(set), (std::vector<bool>{true, false, false, false, false, false, false}));
}

TEST(StrokeSelection, DrawnStrokesKeepTheirPickAndBadInputIsRefused) {
  StrokeSet set = crowded_set();
  set.strokes[10].origin = StrokeOrigin::Drawn;
  set.strokes[10].picked = true;
  SelectionOptions o;
  o.detail = 0.0f;
  select_strokes(set, kMmPerPx, o);
  EXPECT_TRUE(set.strokes[10].picked);
  o.detail = 1.5f;
  EXPECT_THROW(select_strokes(set, kMmPerPx, o), std::exception);
  o.detail = 0.5f;
  EXPECT_THROW(select_strokes(set, 0.0f, o), std::exception);
}

TEST(StrokeSelection, StrengthIsTheInkAlongTheLine) {
  cv::Mat drawing(50, 100, CV_8UC1, cv::Scalar(255));
  drawing.row(20).colRange(0, 50).setTo(0);      // black
  drawing.row(20).colRange(50, 100).setTo(191);  // a quarter ink
  Polyline2D left, right;
  for (int x = 5; x < 45; ++x) left.points.emplace_back(x + 0.5f, 21.5f);  // a pixel off
  for (int x = 55; x < 95; ++x) right.points.emplace_back(x + 0.5f, 20.5f);
  EXPECT_FLOAT_EQ(line_strength(left, drawing), 1.0f);
  EXPECT_NEAR(line_strength(right, drawing), 64.0f / 255.0f, 1e-5);
  EXPECT_FLOAT_EQ(line_strength(Polyline2D{{{10.5f, 40.5f}}, false}, drawing), 0.0f);
}
