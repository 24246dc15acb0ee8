#include "core/pipeline/paint_pipeline.hpp"

#include <algorithm>

#include "core/base/error.hpp"
#include "core/lines/raster.hpp"
#include "core/lines/visibility.hpp"
#include "core/strokes/side_by_side.hpp"

namespace suiboku {

std::string_view simplifier_mode_name(SimplifierMode m) {
  return m == SimplifierMode::Neural ? "neural" : "none";
}

std::optional<SimplifierMode> parse_simplifier_mode(std::string_view name) {
  if (name == "neural") return SimplifierMode::Neural;
  if (name == "none") return SimplifierMode::None;
  return std::nullopt;
}

cv::Mat rough_drawing(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                      const LineOptions& options) {
  return render_lines(extract_visible_lines(mesh, curv, camera, options), camera.width,
                      camera.height);
}

cv::Mat simplified_drawing(const cv::Mat& rough, const PaintOptions& options,
                           const Simplifier* simplifier) {
  if (options.simplifier == SimplifierMode::None) {
    cv::Mat binary = rough >= 128;  // 255 paper, 0 ink
    return binary;
  }
  if (!simplifier) throw Error("the neural simplifier was asked for but no model is loaded");
  return options.simplifier_threshold ? simplifier->simplify(rough, *options.simplifier_threshold)
                                      : simplifier->simplify(rough);
}

namespace {

// An outside polyline beside a longer outside one doubles the silhouette: it is not the outline.
void demote_doubled_outline(RegionPolylines& lines, float mm_per_px,
                            const SelectionOptions& selection) {
  std::vector<std::size_t> outside;
  for (std::size_t i = 0; i < lines.polylines.size(); ++i)
    if (lines.regions[i] == Region::Outside) outside.push_back(i);
  std::stable_sort(outside.begin(), outside.end(), [&](std::size_t a, std::size_t b) {
    return polyline_length(lines.polylines[a]) > polyline_length(lines.polylines[b]);
  });
  std::vector<Polyline2D> shapes;
  for (const std::size_t i : outside) shapes.push_back(lines.polylines[i]);
  std::vector<char> demoted(shapes.size(), 0);
  for (const SideBySideOptions& rule : {selection.clearance, selection.side_by_side})
    for (const auto& [a, b] : side_by_side_pairs(shapes, mm_per_px, rule))
      if (!demoted[a]) demoted[b] = 1;  // b is the shorter: later in the order
  for (std::size_t k = 0; k < shapes.size(); ++k)
    if (demoted[k]) lines.regions[outside[k]] = Region::Inside;
}

// An inner line whose end runs along the outline (a far leg's contour that meets the near leg's,
// a fold that fades into the silhouette) is the painter's line only up to where it joins the
// outline: a run beside an outside polyline (within the selection's clearance) longer than twice
// the clearance is cut off at either end, so the rest is no longer a side-by-side candidate. The
// cut pieces stay inside polylines (for the Pick tool) when they are not specks. A line that runs
// beside the outline all along stays whole (it doubles the outline; the selection passes it).
void cut_inner_ends_beside_outline(RegionPolylines& lines, const cv::Size& image, float mm_per_px,
                                   const PaintOptions& options) {
  const float clearance_px = options.selection.clearance.distance_mm / mm_per_px;
  SideBySideGrid outline(clearance_px, image.width, image.height);
  for (std::size_t i = 0; i < lines.polylines.size(); ++i)
    if (lines.regions[i] == Region::Outside) outline.add(i, lines.polylines[i]);
  const float min_run = 2.0f * clearance_px, speck = options.min_fragment_mm / mm_per_px;
  const std::size_t n = lines.polylines.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Polyline2D line = lines.polylines[i];
    if (lines.regions[i] != Region::Inside || line.closed) continue;
    const float length = polyline_length(line);
    const auto [lead, trail] = outline.end_runs_beside(line);
    const float from = lead > min_run ? lead : 0.0f;
    const float to = trail > min_run ? length - trail : length;
    if ((from == 0.0f && to == length) || to - from < speck) continue;
    lines.polylines[i] = sub_polyline(line, from, to);
    for (const auto& [a, b] : {std::pair{0.0f, from}, std::pair{to, length}}) {
      if (b - a < speck) continue;
      lines.polylines.push_back(sub_polyline(line, a, b));
      lines.regions.push_back(Region::Inside);
    }
  }
}

}  // namespace

float paper_mm_per_px(const Camera& camera, const PaperLayout& paper) {
  return fit_image_to_paper(camera.width, camera.height, paper).scale_mm_per_px;
}

RegionPolylines painter_polylines(const Vectorization& vectorization, float mu, const cv::Mat& mask,
                                  float mm_per_px, const PaintOptions& options) {
  const std::vector<Polyline2D> pieces = vectorization.split(mu);
  const std::vector<Region> piece_regions = classify_regions(pieces, mask, options.silhouette);
  RegionPolylines out;
  for (const Region region : {Region::Outside, Region::Inside}) {
    std::vector<Polyline2D> own;
    for (std::size_t i = 0; i < pieces.size(); ++i)
      if (piece_regions[i] == region) own.push_back(pieces[i]);
    // An outside stroke is always picked, so on the outline a piece shorter than a picked line
    // may be (the selection's min_length_mm) is a speck of it: it joins its neighbour at a
    // fragment's turn, and what stays that short is not the outline's own stroke.
    const float speck_mm = region == Region::Outside
                               ? std::max(options.min_fragment_mm, options.selection.min_length_mm)
                               : options.min_fragment_mm;
    JoinOptions join = region == Region::Outside ? options.outline_join : options.inner_join;
    join.fragment_px = speck_mm / mm_per_px;
    for (Polyline2D& line : join_polylines(own, join)) {
      const float length_mm = polyline_length(line) * mm_per_px;
      if (length_mm < options.min_fragment_mm) continue;
      out.polylines.push_back(std::move(line));
      out.regions.push_back(length_mm < speck_mm ? Region::Inside : region);
    }
  }
  demote_doubled_outline(out, mm_per_px, options.selection);
  cut_inner_ends_beside_outline(out, mask.size(), mm_per_px, options);
  return out;
}

StrokeSet painter_strokes(const RegionPolylines& lines, const cv::Mat& rough, float mm_per_px,
                          const PaintOptions& options) {
  StrokeSet set =
      make_strokes(lines.polylines, lines.regions, options.pick, options.thickness, options.style);
  for (Stroke& s : set.strokes) s.salience = line_strength(s.shape, rough);
  if (options.pick == DefaultPick::Auto) select_strokes(set, mm_per_px, options.selection);
  return set;
}

bool StageHooks::next(int percent, const char* stage) const {
  if (progress) progress(percent, stage);
  return !(cancelled && cancelled());
}

std::optional<PaintResult> paint(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                                 const PaintOptions& options, const Simplifier* simplifier,
                                 const StageHooks& hooks) {
  PaintResult r;
  if (!hooks.next(40, "lines")) return std::nullopt;
  r.rough = rough_drawing(mesh, curv, camera, options.lines);
  if (!hooks.next(60, "simplifier")) return std::nullopt;
  r.simplified = simplified_drawing(r.rough, options, simplifier);
  if (!hooks.next(80, "silhouette")) return std::nullopt;
  r.mask = silhouette_mask(mesh, camera);
  if (!hooks.next(85, "vectorization")) return std::nullopt;
  r.vectorization = std::make_shared<const Vectorization>(r.simplified, options.vectorize);
  const float mm_per_px = paper_mm_per_px(camera, options.paper);
  if (!hooks.next(90, "painter's lines")) return std::nullopt;
  RegionPolylines lines =
      painter_polylines(*r.vectorization, options.vectorize.mu, r.mask, mm_per_px, options);
  if (!hooks.next(95, "strokes and selection")) return std::nullopt;
  r.strokes = painter_strokes(lines, r.rough, mm_per_px, options);
  r.polylines = std::move(lines.polylines);
  r.regions = std::move(lines.regions);
  return r;
}

PaintResult paint(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                  const PaintOptions& options, const Simplifier* simplifier) {
  return *paint(mesh, curv, camera, options, simplifier, StageHooks{});
}

}  // namespace suiboku
