#include "core/base/enum_names.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace suiboku::test_enum {

// An enum of the test's own, opted in the way core's enums are.
enum class Tide : std::uint8_t { Low, Rising, High };
constexpr std::array<std::string_view, 3> enum_names(Tide) {
  return {"low", "rising", "high"};
}

}  // namespace suiboku::test_enum

using namespace suiboku;
using test_enum::Tide;

// Found at compile time too: the names are constants.
static_assert(enum_name(Tide::High) == "high");
static_assert(parse_enum<Tide>("rising") == Tide::Rising);

TEST(EnumNames, EachValueHasTheNameAtItsIndex) {
  EXPECT_EQ(enum_name(Tide::Low), "low");
  EXPECT_EQ(enum_name(Tide::Rising), "rising");
  EXPECT_EQ(enum_name(Tide::High), "high");
}

TEST(EnumNames, ParsingIsExactAndTheInverseOfNaming) {
  for (const Tide t : {Tide::Low, Tide::Rising, Tide::High})
    EXPECT_EQ(parse_enum<Tide>(enum_name(t)), t);
  // Only whole, exact names: no case folding, no prefixes, no index numbers.
  for (const std::string_view bad : {"", "Low", "hig", "highs", " low", "0", "rising\n"})
    EXPECT_FALSE(parse_enum<Tide>(bad).has_value()) << bad;
}
