#include "core/pipeline/paint_pipeline.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/ink/brush_stroke.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/lines/raster.hpp"
#include "core/lines/visibility.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/strokes/painter_statistics.hpp"
#include "core/view/silhouette.hpp"
#include "tests/support/line_sets.hpp"
#include "tests/support/shapes.hpp"

using namespace suiboku;

namespace {

struct Torus {
  Mesh mesh = test::make_torus(1.0f, 0.35f, 48, 24);
  Curvature curv = compute_curvature(mesh);
  Camera camera;
  Torus() {
    OrbitView v;
    v.elevation_deg = 35.0;
    camera = orbit_camera(v, mesh.center, mesh.radius, mesh.V, 200, 200);
  }
};

}  // namespace

TEST(PaintPipeline, SimplifierModeNamesRoundTrip) {
  for (const SimplifierMode m : {SimplifierMode::Neural, SimplifierMode::None})
    EXPECT_EQ(parse_simplifier_mode(simplifier_mode_name(m)), m);
  EXPECT_FALSE(parse_simplifier_mode("Neural"));
  EXPECT_FALSE(parse_simplifier_mode(""));
}

TEST(PaintPipeline, WithoutASimplifierTheRoughDrawingIsBinarisedAtHalfInk) {
  cv::Mat rough(4, 4, CV_8UC1);
  for (int i = 0; i < 16; ++i)
    rough.at<std::uint8_t>(i / 4, i % 4) = static_cast<std::uint8_t>(i * 16);
  PaintOptions o;
  o.simplifier = SimplifierMode::None;
  const cv::Mat b = simplified_drawing(rough, o, nullptr);
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(b.at<std::uint8_t>(i / 4, i % 4), i * 16 >= 128 ? 255 : 0) << i;
  o.simplifier = SimplifierMode::Neural;
  EXPECT_THROW(simplified_drawing(rough, o, nullptr), Error);  // no silent fallback
}

TEST(PaintPipeline, PaintIsItsStagesInOrder) {
  const Torus t;
  PaintOptions o;
  o.simplifier = SimplifierMode::None;
  o.pick = DefaultPick::All;
  const PaintResult r = paint(t.mesh, t.curv, t.camera, o, nullptr);
  const cv::Mat rough = rough_drawing(t.mesh, t.curv, t.camera, o.lines);
  EXPECT_EQ(cv::countNonZero(r.rough != rough), 0);
  EXPECT_EQ(cv::countNonZero(r.mask != silhouette_mask(t.mesh, t.camera)), 0);
  const std::vector<Polyline2D> pieces = vectorize(r.simplified, o.vectorize);
  ASSERT_FALSE(pieces.empty());
  ASSERT_TRUE(r.vectorization);
  EXPECT_EQ(r.vectorization->split(o.vectorize.mu), pieces);
  // The pieces as a painter's lines: joined, specks dropped.
  const RegionPolylines lines = painter_polylines(*r.vectorization, o.vectorize.mu, r.mask,
                                                  paper_mm_per_px(t.camera, o.paper), o);
  ASSERT_FALSE(lines.polylines.empty());
  EXPECT_EQ(r.polylines, lines.polylines);
  EXPECT_EQ(r.regions, lines.regions);
  EXPECT_EQ(r.strokes.num_picked(), lines.polylines.size());  // DefaultPick::All
}

TEST(PaintPipeline, HooksSeeTheStagesAndCanStopBeforeAny) {
  const Torus t;
  PaintOptions o;
  o.simplifier = SimplifierMode::None;
  std::vector<std::string> seen;
  StageHooks hooks;
  hooks.progress = [&](int, const char* s) { seen.emplace_back(s); };
  ASSERT_TRUE(paint(t.mesh, t.curv, t.camera, o, nullptr, hooks));
  EXPECT_EQ(seen, (std::vector<std::string>{"lines", "simplifier", "silhouette", "vectorization",
                                            "painter's lines", "strokes and selection"}));
  hooks.cancelled = [] { return true; };
  seen.clear();
  EXPECT_FALSE(paint(t.mesh, t.curv, t.camera, o, nullptr, hooks));
  EXPECT_EQ(seen.size(), 1u);
}

namespace {

// The camera `paint` takes without a view: the three-quarter default, the up axis guessed.
Camera default_camera(const Mesh& m) {
  OrbitView view = default_painting_view();
  view.up = guess_up_axis(m);
  return test::square_camera(m, view, 1024);
}

// Longest run of consecutive pixels along the mask's outer contour that lie farther than
// `tol` px from any ink of the drawing.
int longest_gap_along_silhouette(const cv::Mat& mask, const cv::Mat& drawing, float tol) {
  cv::Mat distance;
  cv::distanceTransform(drawing >= 128, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  int longest = 0;
  for (const auto& c : contours) {
    int run = 0, first_run = -1;
    for (const cv::Point& p : c) {
      if (distance.at<float>(p) > tol) {
        ++run;
      } else {
        if (first_run < 0) first_run = run;
        longest = std::max(longest, run);
        run = 0;
      }
    }
    longest = std::max(longest, run + std::max(first_run, 0));  // a run across the start
  }
  return longest;
}

}  // namespace

TEST(PaintPipeline, ALowPolySphereHasOneClosedUnbrokenOutline) {
  for (const int levels : {1, 2, 3}) {  // 80, 320 and 1280 faces
    const Mesh m = test::make_icosphere(levels, 1.0f);
    const Curvature curv = compute_curvature(m);
    const Camera cam = default_camera(m);
    // The occluding contour itself: one closed polyline.
    const LineSet lines = extract_lines(m, curv, cam, test::only_lines(LineType::Contour));
    ASSERT_EQ(lines.polylines.size(), 1u) << levels;
    EXPECT_TRUE(lines.polylines[0].closed) << levels;
  }
  // And the painting's outline: one closed outside stroke, at the default view and from the
  // front. (On coarser spheres the smooth contour runs, in places, more than the silhouette
  // tolerance, 3 px, inside the faceted mask, and those pieces count as inside: the 1280-face
  // sphere's outline is whole from the front but not at the default view, docs/painter-strokes.md.)
  const Mesh m = test::make_icosphere(4, 1.0f);
  for (const Camera& cam : {default_camera(m), test::square_camera(m, {}, 1024)}) {
    PaintOptions o;
    o.simplifier = SimplifierMode::None;
    const PaintResult r = paint(m, compute_curvature(m), cam, o, nullptr);
    std::size_t outside = 0;
    for (const Stroke& s : r.strokes.strokes)
      if (s.region == Region::Outside) {
        ++outside;
        EXPECT_TRUE(s.shape.closed);
        EXPECT_TRUE(s.picked);
      }
    EXPECT_EQ(outside, 1u);
  }
}

TEST(PaintPipeline, AFacetedMeshDrawsItsSilhouetteEdgesWhenCreasesAreNotDrawn) {
  const Mesh cube = test::make_cube(1.0f, 2);
  const Camera cam = test::square_camera(cube, {.azimuth_deg = 35.0, .elevation_deg = 25.0}, 512);
  const LineSet lines =
      extract_lines(cube, compute_curvature(cube), cam, test::only_lines(LineType::Contour));
  // The six silhouette edges of a cube seen from a corner, chained into one loop.
  ASSERT_EQ(lines.polylines.size(), 1u);
  EXPECT_TRUE(lines.polylines[0].closed);
  EXPECT_EQ(lines.polylines[0].points.size(), 12u);  // 6 edges of 2 segments each
}

TEST(PaintPipeline, TheElephantsSilhouetteHasNoGapAtItsDefaultView) {
  const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "elephant.ply");
  const Curvature curv = compute_curvature(m);
  // The default view, and the front view, where the crease rule once dashed the outline.
  for (const Camera& cam : {default_camera(m), test::square_camera(m, {}, 1024)}) {
    const cv::Mat rough = rough_drawing(m, curv, cam, LineOptions{});
    const cv::Mat mask = silhouette_mask(m, cam);
    const int gap = longest_gap_along_silhouette(mask, rough, 2.0f);
    RecordProperty("longest_gap_px", gap);
    EXPECT_LE(gap, 2);
  }
}

TEST(PaintPipeline, PainterPolylinesJoinTheOutlineAndDropSpecks) {
  const Mesh m = test::make_icosphere(3, 1.0f);
  const Camera cam = default_camera(m);
  // A circle drawn broken in four with gaps of 5 px, and a speck inside.
  cv::Mat drawing(1024, 1024, CV_8UC1, cv::Scalar(255));
  const cv::Mat mask = silhouette_mask(m, cam);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  ASSERT_EQ(contours.size(), 1u);
  const auto& c = contours[0];
  for (std::size_t i = 0; i < c.size(); ++i)
    if (i % (c.size() / 4) > 5) cv::circle(drawing, c[i], 1, 0, -1);
  cv::circle(drawing, {512, 512}, 2, 0, -1);
  const Vectorization v(drawing);
  PaintOptions o;
  const float mm_per_px = paper_mm_per_px(cam, o.paper);
  EXPECT_NEAR(mm_per_px, 180.0f / 1024.0f, 1e-6);
  ASSERT_GE(v.split(o.vectorize.mu).size(), 4u);
  const RegionPolylines lines = painter_polylines(v, o.vectorize.mu, mask, mm_per_px, o);
  ASSERT_EQ(lines.polylines.size(), 1u);
  EXPECT_EQ(lines.regions[0], Region::Outside);
  EXPECT_TRUE(lines.polylines[0].closed);
}

TEST(PaintPipeline, AnOutlinePieceShorterThanAPickedLineIsNoOutsideStroke) {
  // On a 1024² image of the 200 mm sheet (0.176 mm per px): a 600 × 45 px slab drawn whole, its
  // 45 px (7.9 mm) ends turning 90° from the long sides, and apart from it the top edge alone
  // of a 45 px square. Each short piece is longer than a fragment (6 mm) but shorter than a
  // picked line may be (10 mm).
  cv::Mat mask(1024, 1024, CV_8UC1, cv::Scalar(0)), drawing(1024, 1024, CV_8UC1, cv::Scalar(255));
  cv::rectangle(mask, cv::Rect(200, 300, 600, 45), 255, -1);
  cv::rectangle(drawing, cv::Rect(200, 300, 600, 45), 0, 2);
  cv::rectangle(mask, cv::Rect(450, 700, 45, 45), 255, -1);
  cv::line(drawing, {450, 700}, {494, 700}, 0, 2);
  const Vectorization v(drawing);
  const PaintOptions o;
  const float mm_per_px = 180.0f / 1024.0f;
  const RegionPolylines lines = painter_polylines(v, o.vectorize.mu, mask, mm_per_px, o);
  float outside_mm = 0.0f;
  bool speck_kept = false;
  for (std::size_t i = 0; i < lines.polylines.size(); ++i) {
    const float mm = polyline_length(lines.polylines[i]) * mm_per_px;
    if (lines.regions[i] == Region::Outside) {
      EXPECT_GE(mm, o.selection.min_length_mm) << "an outside stroke reads as a dot";
      outside_mm += mm;
    }
    if (lines.polylines[i].points.front().y() > 650.0f) {
      speck_kept = true;  // the lone edge: kept for the Pick tool, but not the outline's stroke
      EXPECT_EQ(lines.regions[i], Region::Inside);
    }
  }
  EXPECT_TRUE(speck_kept);
  // The slab's short ends joined the long sides: the whole outline is still drawn.
  EXPECT_GT(outside_mm, 0.9f * 2.0f * (600.0f + 45.0f) * mm_per_px);
}

// A far leg's contour that runs along the near leg's outline before it turns inward is drawn from
// where it leaves the outline; the run along it is cut off as a piece of its own. A line that
// meets the outline at a T keeps its whole length.
TEST(PaintPipeline, AnInnerLineIsCutWhereItRunsAlongTheOutline) {
  cv::Mat mask(1024, 1024, CV_8UC1, cv::Scalar(0)), drawing(1024, 1024, CV_8UC1, cv::Scalar(255));
  cv::rectangle(mask, cv::Rect(200, 200, 600, 600), 255, -1);
  cv::rectangle(drawing, cv::Rect(200, 200, 600, 600), 0, 2);
  // 8 px under the top edge (1.4 mm) for 200 px, then a quarter circle of radius 200 px away
  // from it, then straight down; and a T: from the bottom edge straight up.
  std::vector<cv::Point> along;
  for (int x = 250; x <= 450; x += 5) along.emplace_back(x, 208);
  for (int a = 1; a <= 90; ++a) {
    const double t = a * CV_PI / 180.0;
    along.emplace_back(cvRound(450 + 200 * std::sin(t)), cvRound(408 - 200 * std::cos(t)));
  }
  along.emplace_back(650, 700);
  cv::polylines(drawing, along, false, 0, 2);
  cv::line(drawing, {330, 800}, {330, 500}, 0, 2);
  const Vectorization v(drawing);
  const PaintOptions o;
  const float mm_per_px = 180.0f / 1024.0f;
  const float clearance_px = o.selection.clearance.distance_mm / mm_per_px;  // 17 px
  const RegionPolylines lines = painter_polylines(v, o.vectorize.mu, mask, mm_per_px, o);
  const auto off_outline = [&](const Eigen::Vector2f& p) {
    return std::min({p.x() - 200.0f, 800.0f - p.x(), p.y() - 200.0f, 800.0f - p.y()});
  };
  const Polyline2D* curve = nullptr;
  const Polyline2D* t_line = nullptr;
  bool run_cut_off = false;
  for (std::size_t i = 0; i < lines.polylines.size(); ++i) {
    if (lines.regions[i] != Region::Inside) continue;
    const Polyline2D& l = lines.polylines[i];
    const bool vertical = std::abs(l.points.front().x() - 330.0f) < 4.0f &&
                          std::abs(l.points.back().x() - 330.0f) < 4.0f;
    if (vertical) {
      t_line = &l;
    } else if (std::all_of(l.points.begin(), l.points.end(),
                           [&](const auto& p) { return off_outline(p) <= clearance_px + 2.0f; })) {
      run_cut_off = true;  // the run along the top edge, a piece of its own
    } else {
      curve = &l;
    }
  }
  ASSERT_NE(curve, nullptr);
  ASSERT_NE(t_line, nullptr);
  EXPECT_TRUE(run_cut_off);
  EXPECT_GT(off_outline(curve->points.front()), clearance_px * 0.9f);
  EXPECT_GT(off_outline(curve->points.back()), clearance_px * 0.9f);
  // The arc (314 px) and the straight run down (292 px) are kept, bar the part within clearance.
  EXPECT_GT(polyline_length(*curve), 0.85f * (314.0f + 292.0f));
  EXPECT_GT(polyline_length(*t_line), 290.0f);  // the T keeps its length
  std::vector<Polyline2D> picked = {*curve};
  for (std::size_t i = 0; i < lines.polylines.size(); ++i)
    if (lines.regions[i] == Region::Outside) picked.push_back(lines.polylines[i]);
  for (const auto& [a, b] : side_by_side_pairs(picked, mm_per_px, o.selection.clearance))
    EXPECT_NE(a, 0u) << "the kept curve still runs beside the outline";
}

TEST(PaintPipeline, DefaultPaintOfTheBunnyIsAPaintersDrawing) {
  const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  const Curvature curv = compute_curvature(m);
  const Camera cam = default_camera(m);
  const Simplifier simplifier(std::filesystem::path(SUIBOKU_MODELS_DIR) / "simplifier.onnx");
  const PaintOptions o;
  const PaintResult r = paint(m, curv, cam, o, &simplifier);
  const PainterStatistics st = painter_statistics(r.strokes, paper_mm_per_px(cam, o.paper));
  RecordProperty("median_mm", std::to_string(st.median_mm));
  EXPECT_GE(st.median_mm, 25.0f);
  EXPECT_LE(st.short_share, 0.10f);
  EXPECT_GE(st.inside, 3u);
  EXPECT_EQ(st.side_by_side_pairs, 0u);
  // Every stroke carries its strength in the rough drawing.
  for (const Stroke& s : r.strokes.strokes) {
    EXPECT_GE(s.salience, 0.0f);
    EXPECT_LE(s.salience, 1.0f);
  }
}

namespace {

Stroke picked_line(std::vector<Eigen::Vector2f> corners, std::uint64_t id) {
  Stroke s;
  s.id = id;
  s.picked = true;
  s.style.ink = InkStyle::NoutanThick;
  for (std::size_t k = 1; k < corners.size(); ++k) {
    const Eigen::Vector2f a = corners[k - 1], b = corners[k];
    const int n = static_cast<int>(std::ceil((b - a).norm()));
    for (int i = k == 1 ? 0 : 1; i <= n; ++i)
      s.shape.points.push_back(a + (static_cast<float>(i) / n) * (b - a));
  }
  return s;
}

// Darkest value (0 black) of any channel within `r` px of `p` (or anywhere when r < 0).
int darkest(const cv::Mat& bgr, cv::Point p = {}, int r = -1) {
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::Rect box = r < 0 ? cv::Rect(0, 0, gray.cols, gray.rows)
                       : cv::Rect(p.x - r, p.y - r, 2 * r + 1, 2 * r + 1) &
                             cv::Rect(0, 0, gray.cols, gray.rows);
  double lo = 0.0;
  cv::minMaxLoc(gray(box), &lo);
  return static_cast<int>(lo);
}

}  // namespace

TEST(PaintPipeline, NoBlotWhereTwoPickedStrokesMeet) {
  // End to end at a corner, and a stem ending on a bar (a T), on a 512² image of the default
  // sheet.
  const ImageToPaper to_paper = fit_image_to_paper(512, 512, PaperLayout{});
  PaintingOptions po;
  po.dpi = 100.0f;
  const float px_per_image_px = to_paper.scale_mm_per_px * po.dpi / 25.4f;
  for (const auto& [first, second, joint] :
       {std::tuple{picked_line({{100, 300}, {250, 300}}, 1),
                   picked_line({{250, 300}, {250, 150}}, 2), Eigen::Vector2f(250, 300)},
        std::tuple{picked_line({{100, 300}, {400, 300}}, 1),
                   picked_line({{250, 300}, {250, 150}}, 2), Eigen::Vector2f(250, 300)}}) {
    StrokeSet both, one, other;
    both.strokes = {first, second};
    one.strokes = {first};
    other.strokes = {second};
    const int body = std::min(darkest(render_painting(brush_strokes(one, to_paper), po)),
                              darkest(render_painting(brush_strokes(other, to_paper), po)));
    const Eigen::Vector2f j = to_paper.map(joint) * po.dpi / 25.4f;
    const cv::Point at(static_cast<int>(j.x()), static_cast<int>(j.y()));
    const int r = static_cast<int>(std::ceil(12.0f * px_per_image_px));
    const cv::Mat painting = render_painting(brush_strokes(both, to_paper), po);
    EXPECT_GE(darkest(painting, at, r), body - 2);
    // The joint is still inked, and the old overlap did make a blot.
    EXPECT_LT(darkest(painting, at, 2), 200);
    BrushOptions overlap;
    overlap.clear_joints = false;
    EXPECT_LT(darkest(render_painting(brush_strokes(both, to_paper, overlap), po), at, r),
              body - 10);
  }
}
