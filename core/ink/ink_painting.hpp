// The digital ink painting (paper §V.B, the editor's right half; Figs. 12, 16, 17): brush strokes
// (core/ink/brush_stroke.hpp) painted on rice paper.
//
// Each stroke is the sweep of a soft brush's droplet-shaped footprint: a disc of the local width
// t_i, with the tip's tail trailing behind where the brush touches down (a cone 0.8·t_0 long
// before the first sample) — or, for a stroke with per-sample tails (BrushStroke::tail_mm), a
// cone from each sample's disc to the tip of its own tail, in place of that first cone. Coverage is
// antialiased analytically (distance to the centre line against the local radius). Ink tone varies
// along the stroke (Noutan); a Kasure stroke is cut across its width into bristles, each with its
// own dryness threshold: where the running D_kasure exceeds a bristle's threshold that bristle has
// run dry and leaves paper showing — white streaks that grow along the stroke (after Strassmann's
// hairy brushes). Strokes are laid one over the other like ink (each darkens what is under it).
//
//   out: CV_8UC3 (BGR), paper_pixels(paper, dpi); deterministic for a given seed
// An InkRenderer keeps the paper texture and a scratch buffer, so a live preview re-renders only
// the strokes.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/ink/brush_stroke.hpp"
#include "core/ink/paper.hpp"

namespace suiboku {

inline constexpr OptionSpec kDpiOption{
    .flag = "--dpi",
    .value_name = "N",
    .range = {10, 1200, 150, 1},
    .help = "the picture's resolution in dots per inch of the sheet"};

struct PaintingOptions {
  PaperLayout paper;
  float dpi = kDpiOption.range.default_value;
  std::uint64_t seed = 1;              // paper texture and bristles
  cv::Vec3f paper_bgr{228, 240, 246};  // warm rice paper
  cv::Vec3f ink_bgr{28, 22, 20};       // sumi ink
  float droplet_tail = 0.8f;           // tail length in units of the first width
};

class InkRenderer {
 public:
  explicit InkRenderer(const PaintingOptions& options = {});
  cv::Mat render(const std::vector<BrushStroke>& strokes) const;
  cv::Size size() const { return paper_.size(); }
  float px_per_mm() const { return px_per_mm_; }

 private:
  void paint(const BrushStroke& stroke, cv::Mat& canvas) const;
  PaintingOptions options_;
  float px_per_mm_;
  cv::Mat paper_;  // CV_8UC3, the empty paper
  mutable std::vector<float> ink_;
};

cv::Mat render_painting(const std::vector<BrushStroke>& strokes,
                        const PaintingOptions& options = {});

}  // namespace suiboku
