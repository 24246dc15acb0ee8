// Merge along the model: the bridge between two strokes' ends follows the drawing's
// ink — the rough or simplified line image the strokes came from — instead of a straight chord.
// ink_bridge() is a shortest path (A*, 8-connected, steps weighted by their length) over the
// pixels that are ink or within `reach_px` of ink; a step off the ink itself costs
// `off_ink_cost` times its length, so the path keeps to the line where it can. No path (the
// bridge would cross blank paper, an end lies off the ink, or the path is longer than
// `max_length_px`) gives nothing; a gap no wider than `reach_px` is bridged straight: the editor
// then asks for a straight bridge (ui/stroke_canvas.hpp).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace suiboku {

struct InkBridgeOptions {
  int ink_below = 128;         // a CV_8UC1 pixel darker than this is ink (paper 255, ink 0)
  float reach_px = 2.0f;       // the path may pass this close to ink, no farther
  float off_ink_cost = 2.0f;   // per pixel of length off the ink itself
  float max_length_px = 0.0f;  // a longer path is no support (0: no limit)
};

// The path from `from` to `to` (image pixels, pixel centres at integer coordinates), both ends
// included and the points between them the pixels it crosses; nothing when there is none.
// Throws Error when `ink` is not a non-empty CV_8UC1 image.
std::optional<std::vector<Eigen::Vector2f>> ink_bridge(const cv::Mat& ink,
                                                       const Eigen::Vector2f& from,
                                                       const Eigen::Vector2f& to,
                                                       const InkBridgeOptions& options = {});

}  // namespace suiboku
