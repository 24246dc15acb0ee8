// What the cursor points at in the stroke editor: among the strokes within a few screen
// pixels, the one the user sees — picked strokes over unpicked ones, long strokes over specks
// (the 3–20 px fragments a vectorization leaves along a long line): each of the two gives a head
// start of half the tolerance, then the nearest wins (so a plainly nearer stroke still does). The
// editor highlights it on hover and every tool's click takes it (ui/stroke_canvas.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "core/strokes/strokes.hpp"

namespace suiboku {

struct HitPreference {
  float speck_px = 20.0f;   // a stroke shorter than this (image pixels) is a speck
  float head_start = 0.5f;  // per preference, in tolerances
};

// The preferred stroke within `tolerance_px` (image pixels, distance to its segments) of `point`.
std::optional<std::uint64_t> preferred_hit(const StrokeSet& set, const Eigen::Vector2f& point,
                                           float tolerance_px, const HitPreference& pref = {});

// Distance from `point` to a stroke's shape (its segments; the closing one for loops).
float distance_to_stroke(const Polyline2D& shape, const Eigen::Vector2f& point);

}  // namespace suiboku
