// Line drawings for the tests: hand-made polylines for the filters and writers, and the options
// and cameras the extraction tests draw meshes with.
#pragma once

#include <vector>

#include "core/lines/lines.hpp"
#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"

namespace suiboku::test {

// A polyline of `type` through the image points `image`: its world points are (x, y, 0), its
// strength 1 everywhere, visible.
Polyline image_polyline(LineType type, const std::vector<Eigen::Vector2f>& image,
                        bool closed = false);

// The default line options, drawing lines of `type` only.
LineOptions only_lines(LineType type);

// The camera of `view` on the orbit around `mesh`, for a square image of `size` pixels.
Camera square_camera(const Mesh& mesh, const OrbitView& view, int size);

}  // namespace suiboku::test
