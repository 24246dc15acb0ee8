#include "core/lines/line_filters.hpp"

#include <gtest/gtest.h>

#include "tests/support/line_sets.hpp"

using namespace suiboku;
using test::image_polyline;

namespace {

// Open polylines of `type` along the x axis whose image lengths are `lengths` (px), at rows 0, 1, …
LineSet straight_lines(LineType type, const std::vector<float>& lengths) {
  LineSet set;
  float row = 0.0f;
  for (const float length : lengths) {
    set.polylines.push_back(image_polyline(type, {{0.0f, row}, {length, row}}));
    ++row;
  }
  return set;
}

std::vector<float> lengths_of(const LineSet& set) {
  std::vector<float> out;
  for (const Polyline& p : set.polylines) out.push_back(image_length(p));
  return out;
}

}  // namespace

TEST(LineFilters, ImageLengthSumsTheSegmentsAndClosesLoops) {
  // 3-4-5 triangle: open 3 + 4, closed 3 + 4 + 5.
  const std::vector<Eigen::Vector2f> triangle{{10, 10}, {13, 10}, {13, 14}};
  EXPECT_FLOAT_EQ(image_length(image_polyline(LineType::Contour, triangle)), 7.0f);
  EXPECT_FLOAT_EQ(image_length(image_polyline(LineType::Contour, triangle, true)), 12.0f);
  // A closed two-point "loop" is one segment (there is no separate closing segment), and a lone
  // point or an empty line has no length.
  EXPECT_FLOAT_EQ(image_length(image_polyline(LineType::Crease, {{0, 0}, {6, 8}}, true)), 10.0f);
  EXPECT_EQ(image_length(image_polyline(LineType::Crease, {{5, 5}})), 0.0f);
  EXPECT_EQ(image_length(Polyline{}), 0.0f);
  // Only the image counts, not the world points.
  Polyline far = image_polyline(LineType::Boundary, {{0, 0}, {1, 0}});
  far.points = {{0, 0, 0}, {100, 0, 0}};
  EXPECT_FLOAT_EQ(image_length(far), 1.0f);
}

TEST(LineFilters, ShortLinesOfTheChosenTypesGoInOrder) {
  LineSet set = straight_lines(LineType::Suggestive, {5, 15, 9.99f, 10, 30});
  remove_short_polylines(set, 10.0f);
  EXPECT_EQ(lengths_of(set), (std::vector<float>{15, 10, 30}));  // 10 itself is not shorter
  // Only the listed types are filtered: a short contour stays beside a dropped short SC.
  LineSet mixed = straight_lines(LineType::Suggestive, {4, 40});
  mixed.polylines.push_back(image_polyline(LineType::Contour, {{0, 9}, {4, 9}}));
  remove_short_polylines(mixed, 10.0f, LineTypeSet{}.add(LineType::Suggestive));
  ASSERT_EQ(mixed.polylines.size(), 2u);
  EXPECT_EQ(mixed.polylines[0].type, LineType::Suggestive);
  EXPECT_FLOAT_EQ(image_length(mixed.polylines[0]), 40.0f);
  EXPECT_EQ(mixed.polylines[1].type, LineType::Contour);
  // No types: nothing goes.
  LineSet kept = straight_lines(LineType::Crease, {1, 2});
  remove_short_polylines(kept, 10.0f, LineTypeSet{});
  EXPECT_EQ(kept.polylines.size(), 2u);
}

TEST(LineFilters, HiddenPiecesGoAndTheVisibleKeepTheirOrder) {
  LineSet set = straight_lines(LineType::Contour, {1, 2, 3, 4});
  set.polylines[0].visible = false;
  set.polylines[2].visible = false;
  remove_hidden_polylines(set);
  EXPECT_EQ(lengths_of(set), (std::vector<float>{2, 4}));
  remove_hidden_polylines(set);  // nothing more to drop
  EXPECT_EQ(set.polylines.size(), 2u);
}

TEST(LineFilters, OpaqueSetsEveryStrengthToOneAndNothingElse) {
  LineSet set = straight_lines(LineType::ApparentRidge, {10, 20});
  set.polylines[0].strength = {0.0f, 0.25f};
  set.polylines[1].strength = {0.9f, 1.0f};
  set.polylines[1].visible = false;
  const LineSet before = set;
  make_opaque(set);
  ASSERT_EQ(set.polylines.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const Polyline &p = set.polylines[i], &q = before.polylines[i];
    EXPECT_EQ(p.strength, (std::vector<float>{1.0f, 1.0f}));
    EXPECT_EQ(p.image, q.image);
    EXPECT_EQ(p.points, q.points);
    EXPECT_EQ(p.visible, q.visible);
    EXPECT_EQ(p.type, q.type);
  }
}
