// Picked test strokes with known shapes, for planning, drawing and editor tests.
#pragma once

#include "core/pipeline/extraction.hpp"
#include "core/strokes/strokes.hpp"

namespace suiboku::test {

// `count` wavy strokes of 101 points, 300 px long, 120 px apart, all of style `ink`.
StrokeSet wavy_strokes(InkStyle ink, int count = 6);

// An extraction that is only a painting: those strokes on a 1024 × 1024 camera image (no mesh,
// no layers, no vectorization), for the editor's document.
Extraction wavy_painting(InkStyle ink, int count);

}  // namespace suiboku::test
