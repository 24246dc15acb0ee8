// Raster: line drawings to grayscale images — white paper, black antialiased lines, a width per
// line type, strength drawn as opacity. Overlaps take the darker value, so chains of short
// segments draw evenly.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "core/lines/line_types.hpp"

namespace suiboku {

struct RasterOptions {
  // Line widths in pixels per LineType: oc, sc, ar, boundary, crease.
  std::array<float, kLineTypeCount> width_px{2.5f, 2.0f, 2.0f, 2.0f, 2.0f};
  bool draw_hidden = false;   // draw hidden pieces too, light grey and thin
  float hidden_gray = 0.75f;  // their ink: 0 black … 1 white
};

// CV_8UC1 image of the given size; polylines use their `image` positions.
cv::Mat render_lines(const LineSet& lines, int width, int height,
                     const RasterOptions& options = {});

// Draws one antialiased segment of the given width and ink (0..1 darkness at the ends) into a
// CV_8UC1 image, keeping the darker of old and new at each pixel.
void draw_segment(cv::Mat& image, const Eigen::Vector2f& a, const Eigen::Vector2f& b, float width,
                  float ink_a, float ink_b);

}  // namespace suiboku
