// The bent brush (the effect the paper measures in §VIII, Tables II–IV): a brush pressed
// δ below its touch plane bends, and the centre of its footprint on the paper — the contact —
// trails the handle (the tool point the arm moves) and swings round the handle's turns, cutting
// corners. Modelled after the compliant-footprint models of robot brush painting (Karimov et al.,
// Robotics 2024, 13(6):94) as first-order dynamics in the handle's arc length s:
//
//   L = c − h,   dL/ds = −(L + ℓ(δ) t̂) / σ(δ),   L = 0 while the brush is off the paper
//   ℓ(δ) = max(0, lag_mm + lag_per_mm · δ)    the trail behind the handle on a straight run (or,
//                                             given a table of measured (δ, ℓ), interpolated
//                                             through it, constant beyond its ends)
//   σ(δ) = relax_ratio · ℓ(δ)                 the handle distance over which the hairs swing round
//
// On a straight run the contact settles ℓ behind the handle. On a circle of handle radius R, with
// q = σ/R, the steady lag is a = −ℓ/(1 + q²) along t̂ and b = ℓq/(1 + q²) toward the centre: the
// contact runs on a smaller circle. relax_ratio 1 is the pursuit curve (dc/ds = (h − c)/ℓ).
//
//   contact_path     handle samples (x, y) and their descents (< 0: off the paper) → the
//                    contact's positions, integrated exactly per segment (t̂, ℓ, σ held over it)
//   compensate_path  the inverse, for a target contact path sampled about every millimetre and its
//                    descents: at each target sample the handle leads by the steady lag of a
//                    circle of the target's local curvature (quasi-steady), so the contact runs on
//                    the target. Where the target turns by more than pivot_deg within one lag on
//                    either side, the brush is lifted there and set down again on the corner —
//                    as a painter turns the brush — because no handle path makes the trailing
//                    contact turn sharply: `pivot` marks the samples it is set down on (the
//                    previous sample is the incoming run's last, led past the corner).
// A zero lag changes nothing: compensate_path returns the target itself, without pivots.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace suiboku {

struct BrushLag {
  double lag_mm = 0.0;       // ℓ at the touch plane
  double lag_per_mm = 0.0;   // dℓ/dδ
  double relax_ratio = 1.0;  // σ / ℓ
  double pivot_deg = 35.0;   // turns sharper than this within a lag are painted with a pivot
  // Measured (descent, ℓ) pairs, descents increasing: ℓ follows them instead of the line, for a
  // brush whose lag does not grow in proportion to the descent.
  std::vector<std::pair<double, double>> table = {};
  double lag_at(double descent_mm) const;
  bool none() const;
};

// handle.size() == descent.size(); returns one contact per handle sample.
std::vector<Eigen::Vector2d> contact_path(const std::vector<Eigen::Vector2d>& handle,
                                          const std::vector<double>& descent, const BrushLag& lag);

struct CompensatedPath {
  std::vector<Eigen::Vector2d> handle;
  std::vector<double> descent;
  std::vector<bool> pivot;  // set down here after a lift (the first sample is always set down)
  std::vector<std::size_t> source;  // the target sample each handle sample is for
};
CompensatedPath compensate_path(const std::vector<Eigen::Vector2d>& target,
                                const std::vector<double>& descent, const BrushLag& lag);

// The steady lag (a along the handle's heading, b toward its circle's centre) on a handle circle
// of radius `handle_radius_mm` (infinity: a straight run).
Eigen::Vector2d steady_lag(double lag_mm, double relax_mm, double handle_radius_mm);

}  // namespace suiboku
