// Line types and the polyline containers every line stage passes along.
//
//   Polyline.points    k world-space points (k ≥ 2)
//   Polyline.image     k pixel positions of those points under the camera the lines came from
//   Polyline.strength  k values in [0, 1]: the fade of SCs and ARs (1 for the other types), drawn
//                      as opacity
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace suiboku {

enum class LineType : std::uint8_t { Contour, Suggestive, ApparentRidge, Boundary, Crease };
inline constexpr int kLineTypeCount = 5;

// "oc", "sc", "ar", "boundary", "crease".
std::string_view line_type_name(LineType type);
std::optional<LineType> parse_line_type(std::string_view name);

// A set of line types as a bit mask.
struct LineTypeSet {
  unsigned bits = 0;
  static LineTypeSet all() { return {(1u << kLineTypeCount) - 1u}; }
  bool has(LineType t) const { return (bits >> static_cast<unsigned>(t)) & 1u; }
  LineTypeSet& add(LineType t) {
    bits |= 1u << static_cast<unsigned>(t);
    return *this;
  }
};

struct Polyline {
  LineType type = LineType::Contour;
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector2f> image;
  std::vector<float> strength;
  bool closed = false;  // last point connects back to the first
  bool visible = true;  // false for the hidden pieces that hidden-line removal keeps
};

struct LineSet {
  std::vector<Polyline> polylines;
};

}  // namespace suiboku
