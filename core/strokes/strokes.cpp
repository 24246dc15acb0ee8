#include "core/strokes/strokes.hpp"

#include <algorithm>
#include <array>

#include "core/base/error.hpp"

namespace suiboku {
namespace {

template <typename E, std::size_t N>
std::optional<E> parse_name(std::string_view name, const std::array<std::string_view, N>& names) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<E>(i);
  return std::nullopt;
}

constexpr std::array<std::string_view, 2> kRegions{"outside", "inside"};
constexpr std::array<std::string_view, 4> kInks{"noutan-gradient", "noutan-thick", "noutan-light",
                                                "kasure"};
constexpr std::array<std::string_view, 2> kOrigins{"vectorized", "drawn"};
constexpr std::array<std::string_view, 4> kPicks{"outside", "all", "none", "auto"};

}  // namespace

std::string_view region_name(Region r) {
  return kRegions[static_cast<std::size_t>(r)];
}
std::optional<Region> parse_region(std::string_view n) {
  return parse_name<Region>(n, kRegions);
}
std::string_view ink_style_name(InkStyle s) {
  return kInks[static_cast<std::size_t>(s)];
}
std::optional<InkStyle> parse_ink_style(std::string_view n) {
  return parse_name<InkStyle>(n, kInks);
}
std::string_view stroke_origin_name(StrokeOrigin o) {
  return kOrigins[static_cast<std::size_t>(o)];
}
std::optional<StrokeOrigin> parse_stroke_origin(std::string_view n) {
  return parse_name<StrokeOrigin>(n, kOrigins);
}
std::string_view default_pick_name(DefaultPick p) {
  return kPicks[static_cast<std::size_t>(p)];
}
std::optional<DefaultPick> parse_default_pick(std::string_view n) {
  return parse_name<DefaultPick>(n, kPicks);
}

const Stroke* StrokeSet::find(std::uint64_t id) const {
  const auto it =
      std::find_if(strokes.begin(), strokes.end(), [&](const Stroke& s) { return s.id == id; });
  return it == strokes.end() ? nullptr : &*it;
}

std::optional<std::size_t> StrokeSet::index_of(std::uint64_t id) const {
  const Stroke* s = find(id);
  if (!s) return std::nullopt;
  return static_cast<std::size_t>(s - strokes.data());
}

std::size_t StrokeSet::num_picked() const {
  return static_cast<std::size_t>(
      std::count_if(strokes.begin(), strokes.end(), [](const Stroke& s) { return s.picked; }));
}

StrokeSet make_strokes(const std::vector<Polyline2D>& polylines, const std::vector<Region>& regions,
                       DefaultPick pick, const Thickness& thickness, const StrokeStyle& style) {
  if (regions.size() != polylines.size())
    throw Error("make_strokes: one region per polyline is needed");
  StrokeSet set;
  for (std::size_t i = 0; i < polylines.size(); ++i) {
    Stroke s;
    s.id = set.next_id++;
    s.shape = polylines[i];
    s.region = regions[i];
    s.picked =
        pick == DefaultPick::All || ((pick == DefaultPick::Outside || pick == DefaultPick::Auto) &&
                                     s.region == Region::Outside);
    s.thickness = thickness;
    s.style = style;
    set.strokes.push_back(std::move(s));
  }
  return set;
}

}  // namespace suiboku
