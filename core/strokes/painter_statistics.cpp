#include "core/strokes/painter_statistics.hpp"

#include <algorithm>

namespace suiboku {

PainterStatistics painter_statistics(const StrokeSet& strokes, float mm_per_px,
                                     const PainterStatisticsOptions& options) {
  PainterStatistics st;
  std::vector<float> lengths;
  std::vector<Polyline2D> shapes;
  for (const Stroke& s : strokes.strokes) {
    if (!s.picked) continue;
    ++st.picked;
    (s.region == Region::Outside ? st.outside : st.inside) += 1;
    lengths.push_back(polyline_length(s.shape) * mm_per_px);
    shapes.push_back(s.shape);
  }
  if (lengths.empty()) return st;
  for (const float l : lengths) st.total_mm += l;
  const auto shorter =
      std::count_if(lengths.begin(), lengths.end(), [&](float l) { return l < options.short_mm; });
  st.short_share = static_cast<float>(shorter) / static_cast<float>(lengths.size());
  std::sort(lengths.begin(), lengths.end());
  const std::size_t n = lengths.size();
  st.median_mm = n % 2 ? lengths[n / 2] : 0.5f * (lengths[n / 2 - 1] + lengths[n / 2]);
  st.side_by_side_pairs = side_by_side_pairs(shapes, mm_per_px, options.side_by_side).size();
  return st;
}

}  // namespace suiboku
