// Training pairs for the contour simplifier (paper §IV.B; models/simplifier.md): for a mesh and a
// camera, the ROUGH drawing the pipeline makes (visible OC + SC + AR, boundaries and creases at
// the default thresholds, faded, clutter included) and the computed TARGET an ink painter would
// keep, drawn on the ORIGINAL geometry so that every target line lies exactly on an input line:
//   - OC, boundaries and creases as in the input;
//   - SC and AR at stricter thresholds, no ARs in the contour band (|n·v| < ar_min_ndotv, where
//     they only double the outline);
//   - of those, only the chains the coarser feature scale also has: at least support_fraction of
//     a chain's points lie within support_px of a line of the Taubin-smoothed mesh (small-scale
//     detail has no such support);
//   - visible chains only, no SC or AR chain shorter than min_length_px;
//   - opaque, one uniform width.
// Nothing is drawn by hand.
#pragma once

#include <opencv2/core.hpp>
#include <random>

#include "core/lines/lines.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh.hpp"
#include "core/mesh/mesh_smoothing.hpp"
#include "core/view/camera.hpp"

namespace suiboku {

struct TrainingTargetOptions {
  SmoothingOptions smoothing{10, 0.5f, -0.53f};
  float sc_threshold = 0.04f;  // 4 × the default
  float ar_threshold = 0.4f;   // 4 × the default
  float ar_min_ndotv = 0.3f;
  float support_px = 6.0f;  // at 1024 px; scales with the image size
  float support_fraction = 0.5f;
  float min_length_px = 40.0f;  // at 1024 px; scales with the image size
  float width_px = 2.5f;        // at 1024 px; scales with the image size
};

struct TrainingPair {
  cv::Mat input;   // CV_8UC1, white paper, black lines
  cv::Mat target;  // CV_8UC1, same size
};

// Holds the mesh, its smoothed copy and both curvatures, so that many views cost only the
// per-view work.
class TrainingPairRenderer {
 public:
  TrainingPairRenderer(const Mesh& mesh, const TrainingTargetOptions& options = {});
  TrainingPair render(const Camera& camera) const;
  const Mesh& smoothed() const { return smoothed_; }

 private:
  const Mesh& mesh_;
  TrainingTargetOptions options_;
  Curvature curv_;
  Mesh smoothed_;
  Curvature smoothed_curv_;
};

// A random orbit view for training data: azimuth uniform in [0, 360), elevation in [−20, 50],
// distance 3–6 radii, perspective; framed with a 5 % margin.
OrbitView random_training_view(std::mt19937& rng);

}  // namespace suiboku
