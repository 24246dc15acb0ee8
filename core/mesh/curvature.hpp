// Curvature: per-vertex principal curvatures and directions and the curvature-derivative tensor,
// estimated per face and averaged over each vertex's Voronoi area (Rusinkiewicz 2004,
// "Estimating Curvatures and Their Derivatives on Triangle Meshes"; behaviour described in
// docs/line-drawings.md). Computed once per mesh; view-independent. Runs over the cores on big
// meshes (core/base/parallel.hpp) with the very result of one thread.
//
//   e1, e2  n×3  unit principal directions, e2 = N × e1
//   k1, k2  n    principal curvatures, |k1| ≥ |k2| (trimesh2's convention: k1 is the larger in
//                magnitude, not the signed maximum)
//   dcurv   n×4  (C111, C112, C122, C222): the derivative of the second fundamental form in the
//                (e1, e2) frame; the derivative of normal curvature along a unit tangent x is
//                C111 x1³ + 3 C112 x1² x2 + 3 C122 x1 x2² + C222 x2³
//   feature_size  min(0.01 / κ₁₀, 0.05 r): 1 % of the radius of curvature of the flattest 10 %
//                of the mesh (κ₁₀: 10th percentile of |k1| and |k2| over all vertices), capped by
//                the bounding radius r; line thresholds are dimensionless multiples of it
#pragma once

#include "core/mesh/mesh.hpp"

namespace suiboku {

struct Curvature {
  RowMatrixX3f e1, e2;
  Eigen::VectorXf k1, k2;
  RowMatrixX4f dcurv;
  float feature_size = 0.0f;
};

Curvature compute_curvature(const Mesh& mesh);

// The feature size of given curvatures (as above); exposed for tests.
float feature_size(const Eigen::VectorXf& k1, const Eigen::VectorXf& k2, float radius);

}  // namespace suiboku
