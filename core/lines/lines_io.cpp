#include "core/lines/lines_io.hpp"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/view/camera_io.hpp"

namespace suiboku {

std::string lines_to_json(const LineSet& lines, const Camera& camera, const LineDrawingInfo& info) {
  using nlohmann::json;
  json j;
  j["suiboku_lines"] = 1;
  j["mesh"] = info.mesh;
  j["feature_size"] = info.feature_size;
  j["camera"] = json::parse(camera_to_json(camera, std::nullopt));
  json polylines = json::array();
  for (const Polyline& line : lines.polylines) {
    json pts3 = json::array(), pts2 = json::array(), strength = json::array();
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      pts3.push_back({line.points[i].x(), line.points[i].y(), line.points[i].z()});
      pts2.push_back({line.image[i].x(), line.image[i].y()});
      strength.push_back(line.strength[i]);
    }
    polylines.push_back({{"type", std::string(line_type_name(line.type))},
                         {"visible", line.visible},
                         {"closed", line.closed},
                         {"points_2d", pts2},
                         {"points_3d", pts3},
                         {"strength", strength}});
  }
  j["polylines"] = polylines;
  return j.dump() + "\n";
}

std::string lines_to_svg(const LineSet& lines, int width, int height,
                         const RasterOptions& options) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2);
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (int t = 0; t < kLineTypeCount; ++t) {
    const auto type = static_cast<LineType>(t);
    s << "<g id=\"" << line_type_name(type) << "\" fill=\"none\" stroke=\"black\" stroke-width=\""
      << options.width_px[static_cast<std::size_t>(t)]
      << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    for (const Polyline& line : lines.polylines) {
      if (line.type != type || !line.visible || line.image.size() < 2) continue;
      float mean = 0.0f;
      for (float v : line.strength) mean += v;
      mean /= static_cast<float>(line.strength.size());
      s << (line.closed ? "<polygon" : "<polyline") << " stroke-opacity=\"" << std::setprecision(3)
        << mean << std::setprecision(2) << "\" points=\"";
      for (std::size_t i = 0; i < line.image.size(); ++i)
        s << (i ? " " : "") << line.image[i].x() << ',' << line.image[i].y();
      s << "\"/>\n";
    }
    s << "</g>\n";
  }
  s << "</svg>\n";
  return s.str();
}

void save_lines_json(const std::filesystem::path& path, const LineSet& lines, const Camera& camera,
                     const LineDrawingInfo& info) {
  write_file_atomically(path, lines_to_json(lines, camera, info));
}

void save_lines_svg(const std::filesystem::path& path, const LineSet& lines, int width, int height,
                    const RasterOptions& options) {
  write_file_atomically(path, lines_to_svg(lines, width, height, options));
}

}  // namespace suiboku
