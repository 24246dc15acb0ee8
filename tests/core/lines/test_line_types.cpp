#include "core/lines/line_types.hpp"

#include <gtest/gtest.h>

#include <array>

using namespace suiboku;

TEST(LineTypes, NamesAreTheFlagSpellingsAndRoundTrip) {
  // The names --types and the files use (README: oc, sc, ar, boundary, crease), in enum order.
  const std::array<std::string_view, kLineTypeCount> names{"oc", "sc", "ar", "boundary", "crease"};
  for (int t = 0; t < kLineTypeCount; ++t) {
    const auto type = static_cast<LineType>(t);
    EXPECT_EQ(line_type_name(type), names[static_cast<std::size_t>(t)]);
    EXPECT_EQ(parse_line_type(line_type_name(type)), type);
  }
  for (const std::string_view bad : {"ridge", "OC", "", "contour", "oc "})
    EXPECT_FALSE(parse_line_type(bad).has_value()) << bad;
}

TEST(LineTypes, ASetHoldsExactlyWhatWasAdded) {
  LineTypeSet none;
  for (int t = 0; t < kLineTypeCount; ++t) EXPECT_FALSE(none.has(static_cast<LineType>(t)));
  LineTypeSet some;
  some.add(LineType::Suggestive).add(LineType::Crease).add(LineType::Suggestive);  // twice: once
  EXPECT_EQ(some.bits, (1u << 1) | (1u << 4));
  EXPECT_TRUE(some.has(LineType::Suggestive));
  EXPECT_TRUE(some.has(LineType::Crease));
  EXPECT_FALSE(some.has(LineType::Contour));
  EXPECT_FALSE(some.has(LineType::ApparentRidge));
  EXPECT_FALSE(some.has(LineType::Boundary));
  // all(): the five types and nothing beyond them.
  EXPECT_EQ(LineTypeSet::all().bits, 0b11111u);
  LineTypeSet every;
  for (int t = 0; t < kLineTypeCount; ++t) every.add(static_cast<LineType>(t));
  EXPECT_EQ(every.bits, LineTypeSet::all().bits);
}

TEST(LineTypes, ANewPolylineIsAnOpenVisibleContour) {
  const Polyline p;
  EXPECT_EQ(p.type, LineType::Contour);
  EXPECT_FALSE(p.closed);
  EXPECT_TRUE(p.visible);
  EXPECT_TRUE(p.points.empty() && p.image.empty() && p.strength.empty());
  EXPECT_TRUE(LineSet{}.polylines.empty());
}
