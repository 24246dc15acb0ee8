#include "tests/support/strokes.hpp"

#include <cmath>

namespace suiboku::test {

StrokeSet wavy_strokes(InkStyle ink, int count) {
  StrokeSet set;
  for (int k = 0; k < count; ++k) {
    Stroke s;
    s.id = static_cast<std::uint64_t>(k + 1);
    s.picked = true;
    s.style.ink = ink;
    for (int i = 0; i <= 100; ++i)
      s.shape.points.emplace_back(
          100.0f + 3.0f * static_cast<float>(i),
          80.0f + 120.0f * static_cast<float>(k) + 30.0f * std::sin(static_cast<float>(i) / 15.0f));
    set.strokes.push_back(s);
  }
  return set;
}

Extraction wavy_painting(InkStyle ink, int count) {
  Extraction e;
  e.project.camera.width = 1024;
  e.project.camera.height = 1024;
  e.project.strokes = wavy_strokes(ink, count);
  return e;
}

}  // namespace suiboku::test
