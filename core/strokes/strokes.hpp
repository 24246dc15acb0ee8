// The stroke model: the document the artist edits (paper §V) and that the ink preview, the
// B-spline fit and the robot planner all read.
//
//   Stroke.shape      the polyline in image pixels (core/base/polyline2d.hpp)
//   Stroke.picked     drawn in the painting (picked) or only offered in the editor
//   Stroke.region     outside (on the outer silhouette) or inside; outside strokes are picked by
//                     default (§V.B, Fig. 8)
//   Stroke.thickness  t_min, t_max in simulation pixels (defaults 4 and 25, §VI.B); Eq. 3 gives
//                     the width along the stroke (core/strokes/thickness.hpp)
//   Stroke.style      Noutan (gradient, thick or light ink) or Kasure, with the dipped ratio
//                     λ = L_dip / L_brush ∈ [1/12, 7/12] and the dipping time T_dip ∈ [0.5, 3] s
//                     (§VII)
// Every stroke has an id that stays with it through edits; StrokeSet.next_id hands out new ones.
//
// Inputs   make_strokes: polylines in image px, one Region each, a DefaultPick, and the Thickness
//          (simulation px) and StrokeStyle every stroke gets
// Outputs  a StrokeSet: ids 1 … n in the polylines' order, next_id n + 1; find / index_of: the
//          stroke with an id, or null / nullopt
// Errors   make_strokes throws Error when regions and polylines differ in number; nothing else
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/base/enum_names.hpp"
#include "core/base/option_spec.hpp"
#include "core/base/polyline2d.hpp"
#include "core/base/region.hpp"

namespace suiboku {

enum class InkStyle : std::uint8_t { NoutanGradient, NoutanThick, NoutanLight, Kasure };
// Where a stroke came from: the vectorizer (replaced by Split) or the artist (Insert, Merge of
// the artist's strokes), which Split keeps.
enum class StrokeOrigin : std::uint8_t { Vectorized, Drawn };

// The names project files and flags use (core/base/enum_names.hpp).
constexpr std::array<std::string_view, 4> enum_names(InkStyle) {
  return {"noutan-gradient", "noutan-thick", "noutan-light", "kasure"};
}
constexpr std::array<std::string_view, 2> enum_names(StrokeOrigin) {
  return {"vectorized", "drawn"};
}
inline constexpr auto& ink_style_name = enum_name<InkStyle>;
inline constexpr auto& parse_ink_style = parse_enum<InkStyle>;
inline constexpr auto& stroke_origin_name = enum_name<StrokeOrigin>;
inline constexpr auto& parse_stroke_origin = parse_enum<StrokeOrigin>;

// The editable options of a stroke (core/base/option_spec.hpp): widths t_min, t_max in
// simulation pixels (the paper's 4 and 25), λ = L_dip / L_brush in twelfths within [1/12, 7/12],
// T_dip in tenths of a second within [0.5, 3] s (paper §VII, Eqs. 3–6).
inline constexpr OptionSpec kTMinOption{
    .key = "t_min",
    .value_name = "PX",
    .unit = "px",
    .range = {1, 80, 4, 1},
    .help = "the stroke's width at its ends (paper Eq. 3), in simulation pixels",
    .label = SUIBOKU_TRANSLATE_NOOP("suiboku::OptionSpec", "Min width t_min")};
inline constexpr OptionSpec kTMaxOption{
    .key = "t_max",
    .value_name = "PX",
    .unit = "px",
    .range = {2, 80, 25, 1},
    .help = "the stroke's width in its middle (paper Eq. 3), in simulation pixels",
    .label = SUIBOKU_TRANSLATE_NOOP("suiboku::OptionSpec", "Max width t_max")};
inline constexpr OptionSpec kDippedRatioOption{
    .key = "dipped_ratio",
    .value_name = "LAMBDA",
    .range = {1.0 / 12.0, 7.0 / 12.0, 4.0 / 12.0, 12},
    .help = "λ = L_dip / L_brush, how deep the brush dips into the thick ink (paper Eq. 5)",
    .label = SUIBOKU_TRANSLATE_NOOP("suiboku::OptionSpec", "Dipped ratio λ")};
inline constexpr OptionSpec kDipTimeOption{
    .key = "dip_time_s",
    .value_name = "S",
    .unit = "s",
    .range = {0.5, 3, 1.5, 10},
    .help = "T_dip, how long the brush stays in the thick ink (paper Eq. 5)",
    .label = SUIBOKU_TRANSLATE_NOOP("suiboku::OptionSpec", "Dip time T_dip")};

struct Thickness {
  float t_min = kTMinOption.range.default_value;
  float t_max = kTMaxOption.range.default_value;
  bool operator==(const Thickness&) const = default;
};

struct StrokeStyle {
  InkStyle ink = InkStyle::NoutanGradient;
  float dipped_ratio = kDippedRatioOption.range.default_value;  // λ
  float dip_time_s = kDipTimeOption.range.default_value;        // T_dip
  bool operator==(const StrokeStyle&) const = default;
};

inline constexpr float kMinDippedRatio = kDippedRatioOption.range.min,
                       kMaxDippedRatio = kDippedRatioOption.range.max;
inline constexpr float kMinDipTime = kDipTimeOption.range.min,
                       kMaxDipTime = kDipTimeOption.range.max;

struct Stroke {
  std::uint64_t id = 0;
  Polyline2D shape;
  bool picked = false;
  Region region = Region::Inside;
  StrokeOrigin origin = StrokeOrigin::Vectorized;
  Thickness thickness;
  StrokeStyle style;
  // The line's strength in the rough drawing, 0 … 1 (core/strokes/stroke_selection.hpp); 1 for
  // strokes the artist drew.
  float salience = 1.0f;
  bool operator==(const Stroke&) const = default;
};

struct StrokeSet {
  std::vector<Stroke> strokes;
  std::uint64_t next_id = 1;
  bool operator==(const StrokeSet&) const = default;

  const Stroke* find(std::uint64_t id) const;
  std::optional<std::size_t> index_of(std::uint64_t id) const;
  std::size_t num_picked() const;
};

// Strokes from vectorized polylines: fresh ids, the given regions, picked where `pick` says.
// Auto: the automatic selection at a detail (core/strokes/stroke_selection.hpp); make_strokes
// picks the outside strokes for it, the selection the rest.
enum class DefaultPick : std::uint8_t { Outside, All, None, Auto };
constexpr std::array<std::string_view, 4> enum_names(DefaultPick) {
  return {"outside", "all", "none", "auto"};
}
inline constexpr auto& default_pick_name = enum_name<DefaultPick>;
inline constexpr auto& parse_default_pick = parse_enum<DefaultPick>;
StrokeSet make_strokes(const std::vector<Polyline2D>& polylines, const std::vector<Region>& regions,
                       DefaultPick pick, const Thickness& thickness = {},
                       const StrokeStyle& style = {});

}  // namespace suiboku
