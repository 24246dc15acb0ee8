#include "core/ink/brush_model.hpp"

#include <algorithm>
#include <cmath>

namespace suiboku {

void BrushModel::soak(BrushState& b, InkStoneKind stone, double lambda, double dt) const {
  if (dt <= 0.0 || lambda <= 0.0) return;
  if (lambda > b.held) b.held += (lambda - b.held) * (1.0 - std::exp(-ink_.c3 * dt));
  if (stone == InkStoneKind::Thick) {
    if (lambda > b.thick) b.thick += (lambda - b.thick) * (1.0 - std::exp(-ink_.c1 * dt));
  } else {
    b.thick *= std::exp(-ink_.c1 * dt);
  }
  b.painted_mm2 = 0.0;
}

void BrushModel::paint(BrushState& b, double area) const {
  if (area <= 0.0) return;
  b.painted_mm2 += area;
  b.thick *= std::exp(-area / ink_.spend_area_mm2);
}

float BrushModel::tone(const BrushState& b) const {
  const double mix = std::clamp(b.thick / max_noutan_degree(ink_), 0.0, 1.0);
  return static_cast<float>(ink_.light_tone + (ink_.thick_tone - ink_.light_tone) * mix);
}

float BrushModel::dryness(const BrushState& b) const {
  if (b.held <= 1e-9) return 1e3f;  // an empty brush is dry at once
  return static_cast<float>(ink_.c2 * b.painted_mm2 / (2.0 * b.held));
}

double BrushModel::area_before_dry(const BrushState& b) const {
  return std::max(0.0, ink_.dry_onset * 2.0 * b.held / ink_.c2 - b.painted_mm2);
}

}  // namespace suiboku
