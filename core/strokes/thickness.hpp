// Stroke thickness along a stroke, paper Eq. 3: from t_min at both ends to t_max in the middle,
// with the exponent γ (0.6, after Grabli et al. 2010) setting how fast it swells:
//   t_i = [1 − (2i/n)^γ] t_min + (2i/n)^γ t_max            for i < n/2
//   t_i = [1 − (2(n−i)/n)^γ] t_min + (2(n−i)/n)^γ t_max    for i ≥ n/2
// for the sample points i = 1 … n of the stroke.
//
//   out: n widths, out[k] is t_{k+1}
#pragma once

#include <vector>

#include "core/strokes/strokes.hpp"

namespace suiboku {

inline constexpr float kThicknessGamma = 0.6f;

std::vector<float> stroke_thickness(int n, const Thickness& thickness,
                                    float gamma = kThicknessGamma);

}  // namespace suiboku
