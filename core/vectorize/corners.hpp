// Corners of a curve after He & Yung 2008 ("Corner detector based on global and local curvature
// properties"), as the paper uses it for vectorization (§IV.C, Eq. 1):
//   1. curvature κ_i at each point of the chain, from Gaussian-derivative filters at a scale
//      σ that grows with the chain's length (1, 2, 3 px below 100, below 200, from 200 points);
//   2. candidates at the local maxima of |κ|;
//   3. the region of support [i − L_left, i + L_right] of a candidate runs to the nearest
//      curvature minima on either side; a candidate is a round corner, and no corner, when
//      |κ_i| < μ/100 · mean(|κ_j|, j in the region) — μ is the splitting ratio (Eq. 1);
//   4. a candidate whose angle (between the chords to the two ends of its region) is wider than
//      max_angle_deg is a false corner on a nearly straight stretch, and dropped.
// Candidates within min_spacing_px of a sharper one (or of an open chain's end) are dropped
// before step 3, so that no piece is shorter than that and the corner set only shrinks as μ
// grows. End points and junctions are the chain's own ends (core/vectorize/skeleton_chains.hpp).
//
//   points  n pixel positions along the chain (n ≥ 1)
//   closed  the chain is a loop (point n−1 joins point 0)
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/option_spec.hpp"

namespace suiboku {

inline constexpr OptionSpec kMaxCornerAngleOption{
    .key = "max_corner_angle_deg",
    .unit = "deg",
    .range = {0, 180, 160, 1},
    .help = "a corner turns the chain by more than this (He and Yung, step 4)"};
inline constexpr OptionSpec kMinCornerSpacingOption{
    .key = "min_corner_spacing_px",
    .kind = OptionKind::Integer,
    .unit = "px",
    .range = {1, 1000, 5, 1},
    .help = "the least distance along the chain between two corners"};

struct CornerOptions {
  float max_angle_deg = static_cast<float>(kMaxCornerAngleOption.range.default_value);
  int min_spacing_px = static_cast<int>(kMinCornerSpacingOption.range.default_value);
};

// A candidate that passed the μ-independent checks (steps 1, 2, 4 and the spacing).
struct CornerCandidate {
  int index = 0;             // into the chain's points
  float abs_curvature = 0;   // |κ_i|
  float support_mean = 0;    // mean |κ| over the region of support
  float angle_deg = 180.0f;  // angle at the corner
};

// σ of the curvature filter for a chain of n points.
float corner_scale(int n);

// Signed κ at every point, in 1 / pixels (only |κ| matters to the detector).
Eigen::VectorXf chain_curvature(const std::vector<Eigen::Vector2f>& points, bool closed,
                                float sigma);

std::vector<CornerCandidate> corner_candidates(const std::vector<Eigen::Vector2f>& points,
                                               bool closed, const CornerOptions& options = {});

// Step 3 at splitting ratio μ: the indices (ascending) of the candidates that are corners.
std::vector<int> select_corners(const std::vector<CornerCandidate>& candidates, float mu);

}  // namespace suiboku
