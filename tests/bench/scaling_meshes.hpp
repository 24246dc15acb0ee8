// Big meshes for the scaling benchmarks, made reproducibly from the shipped bunny
// (models/bunny.ply, 75,408 faces): decimated with CGAL's edge collapse (Lindstrom–Turk) to a
// base size where needed, then Loop-subdivided (core/mesh/subdivision.hpp), which keeps the
// surface smooth, so that curvature and lines stay meaningful.
#pragma once

#include <string>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace suiboku::bench {

struct ScalingSize {
  std::string name;    // e.g. "1M"
  int base_faces = 0;  // the bunny decimated to about this many faces; 0: the bunny as shipped
  int levels = 0;      // Loop subdivisions after that (×4 faces each)
};

// 10⁴, 3×10⁴, the bunny, 10⁵, 3×10⁵, 10⁶, 2×10⁶ faces.
const std::vector<ScalingSize>& scaling_sizes();
const ScalingSize& scaling_size(const std::string& name);  // throws std::invalid_argument

// The shipped bunny edge-collapsed to about `faces` faces (its boundary kept).
Mesh decimate_mesh(const Mesh& mesh, int faces);

Mesh make_scaling_mesh(const ScalingSize& size);

}  // namespace suiboku::bench
