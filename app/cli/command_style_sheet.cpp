// suiboku-cli style-sheet -o DIR [--dpi N]
// Swatches of the ink model (core/ink/ink_painting.hpp), like the paper's Figs. 12, 16 and 17:
//   DIR/ink_styles.png          the same three strokes in Noutan gradient, thick, light, Kasure
//   DIR/ink_grid_<style>.png    one stroke per cell, dipped ratio λ = 2/12 … 7/12 across,
//                               dipping time T_dip = 0.5 … 3 s down
#include <filesystem>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/commands.hpp"
#include "core/base/error.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/io/image_io.hpp"

namespace suiboku::cli {
namespace {

// Three strokes in a 600 × 200 px simulation image: an S, an arc, a long diagonal.
std::vector<Polyline2D> sample_shapes() {
  Polyline2D s, arc, diagonal;
  for (int i = 0; i <= 200; ++i) {
    const float t = static_cast<float>(i) / 200.0f;
    s.points.emplace_back(30.0f + 160.0f * t, 100.0f + 70.0f * std::sin(6.2832f * t));
    arc.points.emplace_back(300.0f + 80.0f * std::cos(3.1416f * (1.0f - t)),
                            160.0f - 120.0f * std::sin(3.1416f * t));
    diagonal.points.emplace_back(420.0f + 160.0f * t, 170.0f - 140.0f * t);
  }
  return {s, arc, diagonal};
}

Stroke make(const Polyline2D& shape, const StrokeStyle& style, std::uint64_t id) {
  Stroke k;
  k.id = id;
  k.shape = shape;
  k.picked = true;
  k.style = style;
  return k;
}

void label(cv::Mat& img, const std::string& text, float x_mm, float y_mm, float px_per_mm) {
  cv::putText(img, text,
              cv::Point(static_cast<int>(x_mm * px_per_mm), static_cast<int>(y_mm * px_per_mm)),
              cv::FONT_HERSHEY_SIMPLEX, 0.11 * px_per_mm, cv::Scalar(60, 60, 60),
              std::max(1, static_cast<int>(0.25f * px_per_mm)), cv::LINE_AA);
}

// DIR/ink_styles.png: the four styles, one a row, on the same strokes.
void write_ink_styles(const std::filesystem::path& dir, float dpi,
                      const std::vector<Polyline2D>& shapes) {
  const float scale = 0.3f;  // mm per simulation pixel: the 600 px row is 180 mm wide
  PaintingOptions o;
  o.dpi = dpi;
  o.paper = {200.0f, 4 * 70.0f, 0.0f};
  const InkRenderer renderer(o);
  std::vector<BrushStroke> strokes;
  const InkStyle styles[4] = {InkStyle::NoutanGradient, InkStyle::NoutanThick,
                              InkStyle::NoutanLight, InkStyle::Kasure};
  for (int row = 0; row < 4; ++row) {
    const ImageToPaper at{scale, {10.0f, 8.0f + 70.0f * static_cast<float>(row)}};
    const StrokeStyle style{styles[row], styles[row] == InkStyle::Kasure ? 3.0f / 12 : 5.0f / 12,
                            styles[row] == InkStyle::Kasure ? 1.0f : 2.0f};
    for (std::size_t k = 0; k < shapes.size(); ++k)
      strokes.push_back(make_brush_stroke(make(shapes[k], style, 10 * row + k + 1), at));
  }
  cv::Mat img = renderer.render(strokes);
  for (int row = 0; row < 4; ++row)
    label(img, std::string(ink_style_name(styles[row])), 4.0f,
          6.0f + 70.0f * static_cast<float>(row), renderer.px_per_mm());
  write_png(dir / "ink_styles.png", img);
}

// DIR/ink_grid_<style>.png: `shape` in one style, dipped ratio across, dipping time down.
void write_ink_grid(const std::filesystem::path& dir, float dpi, const Polyline2D& shape,
                    InkStyle ink) {
  const float lambdas[6] = {2.0f / 12, 3.0f / 12, 4.0f / 12, 5.0f / 12, 6.0f / 12, 7.0f / 12};
  const float times[6] = {0.5f, 1.0f, 1.5f, 2.0f, 2.5f, 3.0f};
  PaintingOptions o;
  o.dpi = dpi;
  const float cw = 62.0f, ch = 30.0f, left = 16.0f, top = 10.0f;
  o.paper = {left + 6 * cw, top + 6 * ch, 0.0f};
  const InkRenderer renderer(o);
  std::vector<BrushStroke> strokes;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      const ImageToPaper at{
          0.17f,
          {left + cw * static_cast<float>(c) + 8.0f, top + ch * static_cast<float>(r) - 3.0f}};
      strokes.push_back(make_brush_stroke(
          make(shape, {ink, lambdas[c], times[r]}, static_cast<std::uint64_t>(6 * r + c + 1)), at));
    }
  cv::Mat img = renderer.render(strokes);
  const float k = renderer.px_per_mm();
  for (int c = 0; c < 6; ++c)
    label(img, "l=" + std::to_string(c + 2) + "/12", left + cw * static_cast<float>(c) + 12.0f,
          6.0f, k);
  for (int r = 0; r < 6; ++r) {
    char t[16];
    std::snprintf(t, sizeof t, "T=%.1fs", static_cast<double>(times[r]));
    label(img, t, 1.0f, top + ch * static_cast<float>(r) + 16.0f, k);
  }
  write_png(dir / ("ink_grid_" + std::string(ink_style_name(ink)) + ".png"), img);
}

}  // namespace

int run_style_sheet(const Arguments& args) {
  if (!args.positional().empty()) throw UsageError("style-sheet takes no positional arguments");
  const std::filesystem::path dir = args.required(kOutputOption);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw file_error(dir.string(), "output directory does not exist");
  const float dpi =
      static_cast<float>(args.number(kDpiOption).value_or(kDpiOption.range.default_value));
  const auto shapes = sample_shapes();
  write_ink_styles(dir, dpi, shapes);
  for (const InkStyle ink :
       {InkStyle::NoutanGradient, InkStyle::NoutanThick, InkStyle::NoutanLight, InkStyle::Kasure})
    write_ink_grid(dir, dpi, shapes[0], ink);
  std::cout << "wrote " << (dir / "ink_styles.png").string() << " and four ink_grid_*.png\n";
  return 0;
}

}  // namespace suiboku::cli
