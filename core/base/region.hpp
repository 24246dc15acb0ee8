// Where a line lies in the painting: on the outline (the paper's outside contours, picked by
// default, §IV.B) or inside it. The silhouette classifies vectorized lines (core/view/
// silhouette.hpp); every stroke keeps its region (core/strokes/strokes.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "core/base/enum_names.hpp"

namespace suiboku {

enum class Region : std::uint8_t { Outside, Inside };

// The names project files use (core/base/enum_names.hpp).
constexpr std::array<std::string_view, 2> enum_names(Region) {
  return {"outside", "inside"};
}
inline constexpr auto& region_name = enum_name<Region>;
inline constexpr auto& parse_region = parse_enum<Region>;

}  // namespace suiboku
