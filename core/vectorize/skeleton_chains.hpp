// Skeleton chains: a one-pixel-wide skeleton (core/vectorize/thinning.hpp) traced into pixel chains
// that run between end points and junctions, or round closed loops (paper §IV.C, before the corner
// split).
//
//   in:  CV_8UC1 skeleton, non-zero = skeleton pixel
//   out: chains of pixel positions (x = column, y = row), neighbours 8-adjacent; an open chain
//        starts and ends at an end point or a junction pixel (so the three arms of a T are three
//        chains that share the junction pixel); a closed chain lists each pixel once
//
// Before tracing, staircase pixels that do not hold the skeleton together (their neighbours are
// connected without them) are dropped, so every chain pixel has exactly two neighbours; and spurs
// (a branch from a junction to a free end shorter than spur_length_px) are pruned, since thinning
// grows them at bumps of a stroke and each would cut a long curve in two.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/base/option_spec.hpp"

namespace suiboku {

struct PixelChain {
  std::vector<Eigen::Vector2i> pixels;
  bool closed = false;
};

inline constexpr OptionSpec kSpurLengthOption{
    .key = "spur_length_px",
    .kind = OptionKind::Integer,
    .unit = "px",
    .range = {0, 1000, 6, 1},
    .help = "skeleton branches shorter than this are spurs and pruned"};

struct SkeletonOptions {
  int spur_length_px = static_cast<int>(kSpurLengthOption.range.default_value);
};

std::vector<PixelChain> trace_skeleton(const cv::Mat& skeleton,
                                       const SkeletonOptions& options = {});

}  // namespace suiboku
