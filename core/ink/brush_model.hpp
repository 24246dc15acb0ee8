// The brush as the arm carries it (paper §VII.B, Eqs. 5–6 as dynamics): how much ink the hairs
// hold, how much of it is thick ink at the tip, and how far the brush has run dry. The planner uses
// it to decide when to re-dip (before any bristle would run dry), the simulated Dobot uses it to
// paint what the arm does (dobot/sim_painter.hpp), so both agree on one brush.
//
//   soak(stone, λ, dt)   the tip λ·L_brush deep in a stone for dt seconds:
//                          u ← u + (λ − u)(1 − e^{−c3·dt})      (ink held, when λ > u)
//                          k ← k + (λ − k)(1 − e^{−c1·dt})      (thick ink, in the thick stone)
//                          k ← k · e^{−c1·dt}                    (the light stone washes it out)
//                        a constant dwell of T gives u = λ(1 − e^{−c3·T}) and k = D_noutan — the
//                        quantities of Eqs. 6 and 5 — and the brush is refilled (painted area 0)
//   scrape()             drags the brush over a stone's rim: u ← scrape_keep · u
//   paint(area)          spends ink: the painted area grows, thick ink at the tip is spent first
//                        (k ← k · e^{−area / spend_area_mm2}, the Noutan gradient)
//   tone()               light + (thick − light) · k / D_noutan,max   (as the digital painting)
//   dryness()            D_kasure = c2 · area / (2u)                   (Eq. 6, running)
#pragma once

#include "core/ink/ink_model.hpp"

namespace suiboku {

enum class InkStoneKind : std::uint8_t { Light, Thick };

struct BrushState {
  double held = 0.0;         // u: ink held (dimensionless, ≤ λ)
  double thick = 0.0;        // k: thick ink at the tip (D_noutan units)
  double painted_mm2 = 0.0;  // area painted since the brush was last refilled
};

class BrushModel {
 public:
  explicit BrushModel(const InkOptions& ink = {}, double scrape_keep = 0.85)
      : ink_(ink), scrape_keep_(scrape_keep) {}
  void soak(BrushState& b, InkStoneKind stone, double dipped_ratio, double seconds) const;
  void scrape(BrushState& b) const { b.held *= scrape_keep_; }
  void paint(BrushState& b, double area_mm2) const;
  float tone(const BrushState& b) const;
  float dryness(const BrushState& b) const;
  // The area the brush can paint before its first bristle runs dry (D_kasure = dry_onset).
  double area_before_dry(const BrushState& b) const;
  const InkOptions& ink() const { return ink_; }

 private:
  InkOptions ink_;
  double scrape_keep_;
};

}  // namespace suiboku
