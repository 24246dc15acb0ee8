// Vectorize: a binary contour image (the simplifier's output) to junction-free polylines split at
// corners (paper §IV.C): thin (core/vectorize/thinning.hpp), trace pixel chains between end points
// and junctions (core/vectorize/skeleton_chains.hpp), drop chains shorter than min_length_px, and
// split the rest at the He–Yung corners for the splitting ratio μ (core/vectorize/corners.hpp, Eq.
// 1). Closed curves without corners stay closed. Smaller μ breaks long curves into short polylines;
// larger μ keeps them long; the number of polylines never grows with μ.
//
//   in:  CV_8UC1 drawing, ink where the value is below 128 (white paper, black lines)
//   out: polylines with one point per skeleton pixel, at pixel centres
//
// A Vectorization keeps everything that does not depend on μ, so moving the μ slider only
// re-selects corners (microseconds) instead of thinning again.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/base/option_spec.hpp"
#include "core/base/polyline2d.hpp"
#include "core/vectorize/corners.hpp"
#include "core/vectorize/skeleton_chains.hpp"

namespace suiboku {

// The splitting ratio μ (the paper's slider, 160 by default) in whole percent, and the shortest
// chain kept.
inline constexpr OptionSpec kMuOption{
    .key = "mu",
    .flag = "--mu",
    .value_name = "MU",
    .unit = "%",
    .range = {10, 1000, 160, 1},
    .help =
        "splitting ratio: a corner must be sharper than MU percent of the mean curvature "
        "around it (paper Eq. 1); smaller splits the curves into more strokes",
    .label = SUIBOKU_TRANSLATE_NOOP("suiboku::OptionSpec", "Splitting ratio μ")};
inline constexpr OptionSpec kMinLengthOption{
    .key = "min_length_px",
    .flag = "--min-length",
    .value_name = "PX",
    .unit = "px",
    .range = {0, 1e6, 10, 1},
    .help = "skeleton chains shorter than this are dropped as specks"};

struct VectorizeOptions {
  float mu = kMuOption.range.default_value;  // percent of the mean |κ| over the support
  float min_length_px = kMinLengthOption.range.default_value;
  CornerOptions corners;
  SkeletonOptions skeleton;
};

class Vectorization {
 public:
  explicit Vectorization(const cv::Mat& drawing, const VectorizeOptions& options = {});
  std::vector<Polyline2D> split(float mu) const;

 private:
  struct Chain {
    std::vector<Eigen::Vector2f> points;
    bool closed = false;
    std::vector<CornerCandidate> candidates;
  };
  std::vector<Chain> chains_;
};

std::vector<Polyline2D> vectorize(const cv::Mat& drawing, const VectorizeOptions& options = {});

}  // namespace suiboku
