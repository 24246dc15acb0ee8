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
//
// Inputs   λ (dipped ratio) and T_dip (s); a stroke's n centre points C and n widths t (mm);
//          InkOptions (c1, c3 in 1/s, c2 in 1/mm²); a seed for the bristles
// Outputs  D_noutan (a scalar); per sample D_kasure (0 at the first) or the tone in [0, 1];
//          o.bristles dryness thresholds (at least one)
// Errors   none thrown and nothing checked: C and t must be of the same length
#pragma once

#include <vector>

#include "core/base/option_spec.hpp"
#include "core/strokes/strokes.hpp"

namespace suiboku {

// The ink model's constants, stored in a project's painting settings (not on the command line).
inline constexpr OptionSpec kInkC1Option{.key = "c1",
                                         .unit = "1/s",
                                         .range = {1e-4, 100, 1.2, 100},
                                         .help = "the ink's soak rate while dipped (paper Eq. 5)"};
inline constexpr OptionSpec kInkC2Option{
    .key = "c2",
    .unit = "1/mm2",
    .range = {0, 100, 0.0008, 10000},
    .help = "how fast a stroke's painted area spends its ink (paper Eq. 6)"};
inline constexpr OptionSpec kInkC3Option{
    .key = "c3",
    .unit = "1/s",
    .range = {1e-4, 100, 1.5, 100},
    .help = "the ink's spend rate over the stroke's time (paper Eq. 6)"};
inline constexpr OptionSpec kLightToneOption{
    .key = "light_tone",
    .range = {0, 1, 0.30, 100},
    .help = "the light ink's darkness, 0 paper to 1 black"};
inline constexpr OptionSpec kThickToneOption{
    .key = "thick_tone",
    .range = {0, 1, 0.95, 100},
    .help = "the thick ink's darkness, 0 paper to 1 black"};
inline constexpr OptionSpec kSpendAreaOption{
    .key = "spend_area_mm2",
    .unit = "mm2",
    .range = {1e-3, 1e9, 900, 1},
    .help = "Noutan gradient: the painted area over which the thick ink is spent"};
inline constexpr OptionSpec kBristlesOption{.key = "bristles",
                                            .kind = OptionKind::Integer,
                                            .range = {1, 1000, 24, 1},
                                            .help = "Kasure: the bristles across the brush"};
inline constexpr OptionSpec kDryOnsetOption{
    .key = "dry_onset",
    .range = {0, 100, 0.35, 100},
    .help = "Kasure: the dryness D_kasure at which the first bristles run dry"};

struct InkOptions {
  float c1 = static_cast<float>(kInkC1Option.range.default_value);
  float c2 = static_cast<float>(kInkC2Option.range.default_value);  // with t in mm and C in mm
  float c3 = static_cast<float>(kInkC3Option.range.default_value);
  float light_tone = static_cast<float>(kLightToneOption.range.default_value);
  float thick_tone = static_cast<float>(kThickToneOption.range.default_value);
  float spend_area_mm2 = static_cast<float>(kSpendAreaOption.range.default_value);
  int bristles = static_cast<int>(kBristlesOption.range.default_value);
  float dry_onset = static_cast<float>(kDryOnsetOption.range.default_value);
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
