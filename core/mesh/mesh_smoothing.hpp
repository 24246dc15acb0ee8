// Mesh smoothing: Taubin's λ|μ filter (Taubin 1995, "A signal processing approach to fair surface
// design"), which removes small-scale detail without the shrinkage of plain Laplacian smoothing.
// Used to make the simplifier's training targets: the lines of a smoothed mesh are the lines an
// ink painter keeps (models/simplifier.md).
//
//   in:  Mesh (n vertices);  out: a new Mesh with the same faces and moved vertices, rebuilt
//   (normals, areas, adjacency) by build_mesh.
#pragma once

#include "core/mesh/mesh.hpp"

namespace suiboku {

struct SmoothingOptions {
  int iterations = 10;  // λ and μ passes, each
  float lambda = 0.5f;  // shrinking step
  float mu = -0.53f;    // inflating step (|μ| > λ)
};

Mesh smooth_mesh(const Mesh& mesh, const SmoothingOptions& options = {});

}  // namespace suiboku
