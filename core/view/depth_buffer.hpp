// DepthBuffer: the mesh rasterized on the CPU from a camera — nearest camera-space depth and face
// per pixel, plus a slope-scaled depth offset per face (like glPolygonOffset) so that lines lying
// on the surface, contours at grazing angles above all, pass the depth test. No GPU involved.
//
//   nearness     width·height  1/z (perspective) or −z (orthographic) of the nearest surface at
//                              each pixel centre — larger is nearer, and 1/z interpolates linearly
//                              in screen space, so no division per pixel; depth_at() gives z
//   face         width·height  its face id (-1: none)
//   face_offset  m             depth tolerance of each face: slope_factor·max|∂z/∂pixel| (capped)
//                              + constant_offset, in camera-z units
// Back faces are skipped when the mesh is closed and outward (Mesh::closed_outward); on open
// meshes they are kept, since they can be seen through the holes.
#pragma once

#include <vector>

#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"

namespace suiboku {

struct DepthOptions {
  float slope_factor = 1.5f;       // multiples of the face's depth change per pixel
  float max_slope_offset = 0.02f;  // cap of the slope term, in bounding radii
  float constant_offset = 0.002f;  // in bounding radii
};

// Camera-space positions and pixel positions of every vertex (shared by raster passes).
struct ProjectedVertices {
  std::vector<Eigen::Vector3f> camera;  // camera space
  std::vector<Eigen::Vector2f> pixel;   // image position
};
struct DepthBuffer {
  int width = 0, height = 0;
  bool perspective = true;
  std::vector<float> nearness;
  std::vector<int> face;
  std::vector<float> face_offset;
  // Scratch kept for the next view: the projected vertices and which faces were rasterized.
  ProjectedVertices projected;
  std::vector<char> face_drawn;

  int index(int x, int y) const { return y * width + x; }
  // Camera z of the surface at pixel index i (+inf where there is none).
  float depth_at(int i) const {
    const float k = nearness[static_cast<std::size_t>(i)];
    return perspective ? 1.0f / k : -k;  // 1/0 = +inf for an empty perspective pixel
  }
};

DepthBuffer rasterize_depth(const Mesh& mesh, const Camera& camera,
                            const DepthOptions& options = {});
// The same into an existing buffer, reusing its memory (for repeated views: fresh multi-megabyte
// buffers cost more in page faults than the rasterization itself). Runs over the cores with the
// serial pass's result, whatever the number of threads.
void rasterize_depth(const Mesh& mesh, const Camera& camera, const DepthOptions& options,
                     DepthBuffer& out);

ProjectedVertices project_vertices(const Mesh& mesh, const Camera& camera);
// The same into existing vectors (over the cores).
void project_vertices(const Mesh& mesh, const Camera& camera, ProjectedVertices& out);

}  // namespace suiboku
