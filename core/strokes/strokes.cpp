#include "core/strokes/strokes.hpp"

#include <algorithm>

#include "core/base/error.hpp"

namespace suiboku {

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
