// Hidden-line removal in image space on the CPU: each polyline is sampled along its image every
// `step_px`, each sample is depth-tested against the DepthBuffer (with the face's slope-scaled
// offset, within one pixel), short flickers are smoothed away, and the polyline is cut where
// visibility changes. Samples outside the image count as hidden.
#pragma once

#include "core/lines/line_types.hpp"
#include "core/lines/lines.hpp"
#include "core/view/camera.hpp"
#include "core/view/depth_buffer.hpp"

namespace suiboku {

struct VisibilityOptions {
  float step_px = 0.5f;     // sampling step along the image of each segment
  float min_run_px = 2.0f;  // shorter visible or hidden runs take their neighbours' state
  bool keep_hidden = true;  // keep hidden pieces (visible = false) in the output
};

// True where the world point is in the image and not behind the surface at its pixel or at one
// of the 8 pixels around it.
bool point_visible(const Eigen::Vector3f& world, const Camera& camera, const DepthBuffer& depth);

LineSet remove_hidden_lines(const LineSet& lines, const Camera& camera, const DepthBuffer& depth,
                            const VisibilityOptions& options = {});

// The usual composition: extract_lines, then a depth buffer of the same mesh, then
// remove_hidden_lines (hidden pieces kept, marked).
LineSet extract_visible_lines(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                              const LineOptions& options = {});

}  // namespace suiboku
