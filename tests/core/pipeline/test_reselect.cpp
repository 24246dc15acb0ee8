#include "core/pipeline/reselect.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/base/error.hpp"
#include "core/pipeline/paint_pipeline.hpp"

using namespace suiboku;

namespace {

Stroke line(std::uint64_t id, Eigen::Vector2f a, Eigen::Vector2f b, Region region, bool picked,
            StrokeOrigin origin = StrokeOrigin::Vectorized) {
  Stroke s;
  s.id = id;
  for (int i = 0; i <= 50; ++i) s.shape.points.push_back(a + (i / 50.0f) * (b - a));
  s.region = region;
  s.picked = picked;
  s.origin = origin;
  return s;
}

// An outline square on the default 1024² camera, inner lines from 20 to 700 px (about 3.5 to
// 120 mm on the default sheet) far apart, a picked and an unpicked stroke the artist drew.
Project square_project() {
  Project p;
  auto& s = p.strokes.strokes;
  s.push_back(line(1, {60, 60}, {960, 60}, Region::Outside, true));
  s.push_back(line(2, {960, 60}, {960, 960}, Region::Outside, true));
  s.push_back(line(3, {960, 960}, {60, 960}, Region::Outside, true));
  s.push_back(line(4, {60, 960}, {60, 60}, Region::Outside, true));
  for (int i = 0; i < 10; ++i) {
    const float y = 120.0f + 70.0f * static_cast<float>(i);
    s.push_back(line(10 + i, {150, y}, {150.0f + 20.0f + 75.0f * i, y}, Region::Inside, false));
  }
  s.push_back(line(30, {800, 150}, {800, 300}, Region::Inside, true, StrokeOrigin::Drawn));
  s.push_back(line(31, {850, 150}, {850, 300}, Region::Inside, false, StrokeOrigin::Drawn));
  p.strokes.next_id = 32;
  return p;
}

bool contains(const std::vector<std::uint64_t>& ids, std::uint64_t id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

TEST(Reselect, DetailZeroPicksTheOutlineAndTheArtistsPicksOnly) {
  Project p = square_project();
  p.strokes.strokes[6].picked = true;  // an inside stroke picked by hand gives way
  EXPECT_EQ(reselect(p, 0.0f), (std::vector<std::uint64_t>{1, 2, 3, 4, 30}));
}

TEST(Reselect, RaisingTheDetailNeverUnpicksAndAddsTheLongestInnerLinesFirst) {
  const Project p = square_project();
  std::vector<std::uint64_t> before = reselect(p, 0.0f);
  for (const float d : {0.25f, 0.5f, 0.75f, 1.0f}) {
    const std::vector<std::uint64_t> now = reselect(p, d);
    for (const std::uint64_t id : before) EXPECT_TRUE(contains(now, id)) << d << " " << id;
    // Equal strength: an inner line picked means every longer one is too.
    for (int i = 0; i < 9; ++i) {
      if (contains(now, 10 + i)) {
        EXPECT_TRUE(contains(now, 11 + i)) << d << " " << i;
      }
    }
    EXPECT_FALSE(contains(now, 31));  // the artist left it unpicked
    before = now;
  }
  EXPECT_GT(before.size(), reselect(p, 0.0f).size());  // detail 1 adds inner lines
  // The project itself is untouched.
  EXPECT_FALSE(p.strokes.strokes[4].picked);
}

TEST(Reselect, ADetailOutsideItsRangeIsRefused) {
  EXPECT_THROW(reselect(square_project(), 1.5f), Error);
  EXPECT_THROW(reselect(square_project(), -0.1f), Error);
}
