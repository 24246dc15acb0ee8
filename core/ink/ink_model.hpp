// The ink model shared by the digital painting (core/ink/ink_painting.hpp) and the simulated Dobot:
// how much thick ink a dip mixes in (Noutan, paper Eq. 5) and how dry the brush runs along a
// stroke (Kasure, Eq. 6), turned into an ink tone along the stroke and a dryness per bristle.
//
//   D_noutan = λ (1 − e^{−c1·T_dip})                                     (Eq. 5)
//   D_kasure = c2 Σ (t_i + t_{i+1}) ‖C_i − C_{i+1}‖ / (2 λ (1 − e^{−c3·T_dip}))   (Eq. 6)
// with λ = L_dip / L_brush the dipped ratio and T_dip the dipping time. D_kasure is evaluated as
// a running sum — the area painted so far over the ink taken up — so it grows along the stroke.
//
// Tones are ink darkness in [0, 1] (0 paper, 1 black). Noutan's tone rises with D_noutan from the
// light ink's to the thick ink's: so a painting gets darker as λ and T_dip grow (the paper's
// Fig. 15). The defaults of c1, c2, c3 make λ matter more than T_dip for Kasure (Fig. 17): the
// exponential saturates within the T_dip range while λ enters linearly.
#pragma once

#include <vector>

#include "core/strokes/strokes.hpp"

namespace suiboku {

struct InkOptions {
  float c1 = 1.2f;             // 1/s, Eq. 5
  float c2 = 0.0008f;          // 1/mm², Eq. 6 (with t in mm and C in mm)
  float c3 = 1.5f;             // 1/s, Eq. 6
  float light_tone = 0.30f;    // darkness of the light ink
  float thick_tone = 0.95f;    // darkness of the thick ink
  float spend_area_mm2 = 900;  // Noutan gradient: thick ink spent over this painted area
  int bristles = 24;           // Kasure: bristles across the brush
  float dry_onset = 0.35f;     // Kasure: D_kasure at which the first bristles run dry
};

float noutan_degree(float dipped_ratio, float dip_time_s, const InkOptions& o = {});
// The largest D_noutan the style ranges allow (λ = 7/12, T_dip = 3 s): tones are scaled by it.
float max_noutan_degree(const InkOptions& o = {});

// Running D_kasure at each sample of a stroke: centre points C (mm) and widths t (mm), n each.
std::vector<float> kasure_degree(const std::vector<Eigen::Vector2f>& centre,
                                 const std::vector<float>& width, float dipped_ratio,
                                 float dip_time_s, const InkOptions& o = {});

// Ink darkness at each sample for a stroke of the given style (n samples, widths in mm).
std::vector<float> stroke_tone(const std::vector<Eigen::Vector2f>& centre,
                               const std::vector<float>& width, const StrokeStyle& style,
                               const InkOptions& o = {});

// Dryness threshold of each bristle (o.bristles values in [dry_onset, 1 + dry_onset)), seeded:
// bristle k paints while D_kasure < threshold[k].
std::vector<float> bristle_thresholds(std::uint64_t seed, const InkOptions& o = {});

}  // namespace suiboku
