// Hand-made line drawings for the tests of the line stages' filters and writers.
#pragma once

#include <vector>

#include "core/lines/line_types.hpp"

namespace suiboku::test {

// A polyline of `type` through the image points `image`: its world points are (x, y, 0), its
// strength 1 everywhere, visible.
Polyline image_polyline(LineType type, const std::vector<Eigen::Vector2f>& image,
                        bool closed = false);

}  // namespace suiboku::test
