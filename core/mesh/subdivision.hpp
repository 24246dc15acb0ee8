// Loop subdivision (Loop 1987, "Smooth Subdivision Surfaces Based on Triangles"): every triangle
// is split into four at its edge midpoints, and the vertices are moved by Loop's masks so that
// the surface converges to a smooth (C² away from extraordinary vertices) limit: curvature stays
// meaningful, not faceted. Used to make big meshes from the shipped ones for the scaling
// benchmarks (docs/benchmarks.md).
//
//   in:  Mesh (n vertices, e edges, m faces)
//   out: a new Mesh of n + e vertices and 4m faces, rebuilt (welded, renumbered along the Morton
//        curve, normals, areas, adjacency) by build_mesh
//   interior edge point: 3/8 (a + b) + 1/8 (c + d)      (c, d: the opposite corners)
//   interior vertex:     (1 − kβ) v + β Σ neighbours, β = (5/8 − (3/8 + 1/4 cos 2π/k)²) / k
//   boundary edge point: (a + b) / 2;  boundary vertex: 3/4 v + 1/8 (its two boundary neighbours)
// Orientation is kept, so a closed, outward mesh stays closed and outward. Vertices on a
// non-manifold edge, or with other than two boundary edges, are kept where they are.
#pragma once

#include "core/mesh/mesh.hpp"

namespace suiboku {

Mesh subdivide_loop(const Mesh& mesh);

// `levels` passes of subdivide_loop (0: a copy).
Mesh subdivide_loop(const Mesh& mesh, int levels);

}  // namespace suiboku
