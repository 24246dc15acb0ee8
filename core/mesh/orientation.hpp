// Face orientation repair: every triangle wound counter-clockwise seen from outside, which the
// line extraction assumes (the contour's trimming by kr > 0, the suggestive contours' DwKr > 0
// and the apparent ridges' sign all flip on a surface whose normals point inward: an inside-out
// mesh loses its occluding contours). Scanned and exported meshes are often inside out (about one
// in twelve of Debian's CGAL sample meshes) or wound inconsistently.
//
// The approach of libigl's bfs_orient + orient_outward, on Mesh's own adjacency:
//   1. consistency: a breadth-first walk over each connected component (faces joined by edges
//      with exactly two faces) flips a face whose shared edge runs the same way as its
//      neighbour's, so that every such edge is used once in each direction;
//   2. outward: a component whose faces, on average, face its area-weighted centroid
//      (Σ (p0 − c)·((p1 − c) × (p2 − c)) < 0, six times its signed volume when closed) is flipped
//      whole. A component whose sum is within 10⁻³ · area · extent of zero (a flat sheet) has no
//      outside and is left as it is.
// A non-orientable component (a Möbius strip) keeps the walk's orientation; the edges it cannot
// make consistent are counted.
//
//   in:  m.V n×3, m.F m×3, and m.E, m.EF, m.FE from the adjacency (build_mesh's order)
//   out: m.F with some rows' last two vertices swapped; adjacency and normals are then stale
#pragma once

#include "core/mesh/mesh.hpp"

namespace suiboku {

struct OrientationReport {
  int flipped_faces = 0;
  int components = 0;
  int non_orientable_edges = 0;  // edges used twice in one direction after the walk
};

OrientationReport orient_faces_outward(Mesh& m);

}  // namespace suiboku
