// The paper a painting lives on: its size in millimetres, the similarity that places the
// simulation image (the camera's pixels, where strokes are edited) on it, and a rice-paper
// texture. Everything is defined in millimetres, so a painting renders the same at any dpi.
//
//   ImageToPaper.map(p)  = offset_mm + scale_mm_per_px · p   (image pixels → paper mm, y down)
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>

#include "core/base/option_spec.hpp"
#include "core/strokes/stroke_bounds.hpp"

namespace suiboku {

// The sheet's sides and margin in millimetres (core/base/option_spec.hpp): the defaults, and
// the ranges a project file is held to (a margin must also leave room to paint).
inline constexpr OptionSpec kPaperWidthOption{.key = "width_mm",
                                              .value_name = "MM",
                                              .unit = "mm",
                                              .range = {10, 5000, 200, 1},
                                              .help = "the sheet's width"};
inline constexpr OptionSpec kPaperHeightOption{.key = "height_mm",
                                               .value_name = "MM",
                                               .unit = "mm",
                                               .range = {10, 5000, 200, 1},
                                               .help = "the sheet's height"};
inline constexpr OptionSpec kPaperMarginOption{
    .key = "margin_mm",
    .value_name = "MM",
    .unit = "mm",
    .range = {0, 1000, 10, 1},
    .help = "the blank border the painting is fitted inside"};

struct PaperLayout {
  float width_mm = kPaperWidthOption.range.default_value;
  float height_mm = kPaperHeightOption.range.default_value;
  float margin_mm = kPaperMarginOption.range.default_value;
  bool operator==(const PaperLayout&) const = default;
};

struct ImageToPaper {
  float scale_mm_per_px = 1.0f;
  Eigen::Vector2f offset_mm = Eigen::Vector2f::Zero();
  Eigen::Vector2f map(const Eigen::Vector2f& px) const { return offset_mm + scale_mm_per_px * px; }
};

// The image of width × height pixels, scaled uniformly to fit inside the margins, centred.
ImageToPaper fit_image_to_paper(int width_px, int height_px, const PaperLayout& paper);
// A painting's frame (core/strokes/stroke_bounds.hpp) fitted the same way: the mapping the
// preview, the plan's preview and the GUI share.
ImageToPaper fit_frame_to_paper(const PaintingFrame& frame, const PaperLayout& paper);

// Pixels of a rendering of the paper at `dpi`.
cv::Size paper_pixels(const PaperLayout& paper, float dpi);

// Rice paper at `dpi`: CV_32FC1 brightness factors around 1 — a soft mottling on a 3 mm scale
// and long thin fibres, all placed in millimetres from `seed`, so the same paper comes out at
// every dpi.
cv::Mat rice_paper_texture(const PaperLayout& paper, float dpi, std::uint64_t seed);

}  // namespace suiboku
