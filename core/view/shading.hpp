// Shading: a Lambert render of the mesh from a camera on the CPU — the GUI's "refer to the
// original model" view and a debugging aid. Smooth (interpolated vertex normals), lit from a
// light fixed to the camera, two-sided, on a white ground, antialiased by supersampling.
#pragma once

#include <opencv2/core.hpp>

#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"
#include "core/view/depth_buffer.hpp"

namespace suiboku {

struct ShadingOptions {
  Eigen::Vector3f light_dir{-0.4f, -0.6f,
                            -1.0f};  // towards the light, camera space (x right, y down)
  float ambient = 0.15f;
  float background = 1.0f;  // 0 black … 1 white
  int supersample = 2;      // rendered at this many times the size per axis, then averaged down
};

// CV_8UC1 image of the camera's size.
cv::Mat render_shaded(const Mesh& mesh, const Camera& camera, const ShadingOptions& options = {});

// Scales a camera's image (size, focal length, principal point) by `factor`, same view.
Camera scaled_camera(const Camera& camera, int factor);

}  // namespace suiboku
