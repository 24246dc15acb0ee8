// DepthBuffer: the mesh rasterized on the CPU from a camera — nearest camera-space depth and face
// per pixel, plus a slope-scaled depth offset per face (like glPolygonOffset) so that lines lying
// on the surface, contours at grazing angles above all, pass the depth test. No GPU involved.
//
//   depth        width·height  camera z of the nearest surface at each pixel centre (+inf: none)
//   face         width·height  its face id (-1: none)
//   face_offset  m             depth tolerance of each face: slope_factor·max|∂z/∂pixel| (capped)
//                              + constant_offset, in camera-z units
#pragma once

#include <vector>

#include "core/camera.hpp"
#include "core/mesh.hpp"

namespace suiboku {

struct DepthOptions {
  float slope_factor = 1.5f;        // multiples of the face's depth change per pixel
  float max_slope_offset = 0.02f;   // cap of the slope term, in bounding radii
  float constant_offset = 0.002f;   // in bounding radii
};

struct DepthBuffer {
  int width = 0, height = 0;
  std::vector<float> depth;
  std::vector<int> face;
  std::vector<float> face_offset;

  int index(int x, int y) const { return y * width + x; }
};

DepthBuffer rasterize_depth(const Mesh& mesh, const Camera& camera, const DepthOptions& options = {});

// Camera-space positions and pixel positions of every vertex (shared by raster passes).
struct ProjectedVertices {
  std::vector<Eigen::Vector3f> camera;  // camera space
  std::vector<Eigen::Vector2f> pixel;   // image position
};
ProjectedVertices project_vertices(const Mesh& mesh, const Camera& camera);

}  // namespace suiboku
