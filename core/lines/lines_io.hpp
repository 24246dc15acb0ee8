// Line drawings out: JSON (the polylines with type, strength and visibility, and the camera) and
// SVG (one <g> per line type, a <polyline> per visible polyline, widths in pixels). Writes are
// atomic.
#pragma once

#include <filesystem>
#include <string>

#include "core/lines/line_types.hpp"
#include "core/lines/raster.hpp"
#include "core/view/camera.hpp"

namespace suiboku {

struct LineDrawingInfo {
  std::string mesh;  // the mesh file the lines came from
  float feature_size = 0.0f;
};

std::string lines_to_json(const LineSet& lines, const Camera& camera, const LineDrawingInfo& info);
std::string lines_to_svg(const LineSet& lines, int width, int height, const RasterOptions& options);

void save_lines_json(const std::filesystem::path& path, const LineSet& lines, const Camera& camera,
                     const LineDrawingInfo& info);
void save_lines_svg(const std::filesystem::path& path, const LineSet& lines, int width, int height,
                    const RasterOptions& options);

}  // namespace suiboku
