// Mesh: a welded, cleaned triangle mesh with the per-vertex and connectivity data that the line
// extraction needs (paper §IV.A; normals and point areas as in trimesh2, see
// docs/line-drawings.md).
//
//   V  n×3  positions                       F   m×3  triangles (vertex ids, CCW seen from outside)
//   N  n×3  unit vertex normals (Max 1999)   FN  m×3  unit face normals
//   point_area  n    mixed-Voronoi area per vertex (Meyer et al. 2003)
//   corner_area m×3  the share of face f's area given to its corner k
//   E   e×2  undirected edges (E(i,0) < E(i,1))
//   EF  e×2  faces on each side of an edge (-1 where there is none)
//   FE  m×3  FE(f,k) is the edge from F(f,k) to F(f,(k+1)%3)
//   vertex_faces  CSR lists of the faces around each vertex
#pragma once

#include <string>
#include <vector>

#include "core/base/types.hpp"

namespace suiboku {

struct Mesh {
  RowMatrixX3f V;
  RowMatrixX3i F;
  RowMatrixX3f N;
  RowMatrixX3f FN;
  Eigen::VectorXf point_area;
  RowMatrixX3f corner_area;
  RowMatrixX2i E;
  RowMatrixX2i EF;
  RowMatrixX3i FE;
  std::vector<int> vertex_face_offsets;  // size n+1
  std::vector<int> vertex_faces;         // faces of vertex v: [offsets[v], offsets[v+1])
  std::vector<Eigen::Vector2i> vertex_face_opposite;  // per entry of vertex_faces: the face's
                                                      // other two vertices, in face order
  std::vector<int> boundary_edges;                    // edges with one face
  int non_manifold_edges = 0;                         // edges with more than two faces
  // Watertight, manifold, every edge used once in each direction, normals outward (positive
  // volume): back faces are then always hidden and rasterization may skip them.
  bool closed_outward = false;
  Eigen::Vector3f center = Eigen::Vector3f::Zero();  // bounding sphere
  float radius = 0.0f;

  int num_vertices() const { return static_cast<int>(V.rows()); }
  int num_faces() const { return static_cast<int>(F.rows()); }
  int num_edges() const { return static_cast<int>(E.rows()); }
};

// What cleaning did, for summaries and tests.
struct MeshCleanReport {
  int welded_vertices = 0;   // vertices merged into an earlier one at the same position
  int degenerate_faces = 0;  // faces dropped: repeated vertex or zero area
  int unused_vertices = 0;   // vertices no face refers to, dropped
  int flipped_faces = 0;     // faces turned to wind consistently, outward (core/mesh/orientation)
  int non_orientable_edges = 0;  // edges a non-orientable surface leaves used twice one way
};

// Coordinates beyond this are refused: squared distances (areas, the bounding sphere) must stay
// finite in float.
inline constexpr float kMaxMeshCoordinate = 1e9f;

// Builds a Mesh from raw triangles: welds vertices at identical positions, drops degenerate
// faces and unreferenced vertices, renumbers vertices and faces along a space-filling curve for
// memory locality (ids differ from the input's), orients the faces consistently and outward
// (core/mesh/orientation.hpp), then computes normals, areas, adjacency and the bounding sphere.
// Throws Error when nothing is left, a face id is out of range or a coordinate is not finite or
// beyond ±kMaxMeshCoordinate. `source` names the input in messages.
Mesh build_mesh(const RowMatrixX3f& V, const RowMatrixX3i& F, const std::string& source,
                MeshCleanReport* report = nullptr);

}  // namespace suiboku
