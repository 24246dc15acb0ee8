// Picked test strokes with known shapes, for planning and drawing tests.
#pragma once

#include "core/strokes/strokes.hpp"

namespace suiboku::test {

// `count` wavy strokes of 101 points, 300 px long, 120 px apart, all of style `ink`.
StrokeSet wavy_strokes(InkStyle ink, int count = 6);

}  // namespace suiboku::test
