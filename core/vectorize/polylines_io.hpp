// Vectorized polylines out: a JSON document for `suiboku-cli vectorize`, and a preview image with
// each polyline in its own colour (end points marked) for the docs and for eyeballing μ.
//
//   { "suiboku_polylines": 1, "width": W, "height": H, "mu": 160,
//     "polylines": [{"closed": false, "points": [[x, y], …]}, …] }
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/base/polyline2d.hpp"

namespace suiboku {

std::string polylines_to_json(const std::vector<Polyline2D>& polylines, int width, int height,
                              float mu);
void save_polylines_json(const std::filesystem::path& path,
                         const std::vector<Polyline2D>& polylines, int width, int height, float mu);

// CV_8UC3 on white: polyline k in the k-th colour of a golden-ratio hue sequence, 2 px wide, its
// end points as small dark dots; `faded` (if given, one flag per polyline) draws those light.
cv::Mat draw_polylines_coloured(const std::vector<Polyline2D>& polylines, int width, int height,
                                const std::vector<bool>* faded = nullptr);

}  // namespace suiboku
