#include "core/view/silhouette.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/pipeline/paint_pipeline.hpp"
#include "tests/support/shapes.hpp"

using namespace suiboku;

namespace {

// Fraction of the silhouette-edge pixels within `tol` px of a picked stroke.
double silhouette_coverage(const PaintResult& r, float tol) {
  cv::Mat strokes(r.mask.size(), CV_8UC1, cv::Scalar(255));
  for (const Stroke& s : r.strokes.strokes) {
    if (!s.picked) continue;
    std::vector<cv::Point> pts;
    for (const auto& p : s.shape.points)
      pts.emplace_back(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
    cv::polylines(strokes, pts, s.shape.closed, 0, 1, cv::LINE_8);
  }
  cv::Mat distance;
  cv::distanceTransform(strokes, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const cv::Mat edges = silhouette_edges(r.mask);
  int near = 0, total = 0;
  for (int y = 0; y < edges.rows; ++y)
    for (int x = 0; x < edges.cols; ++x)
      if (edges.at<uchar>(y, x)) {
        ++total;
        near += distance.at<float>(y, x) <= tol;
      }
  return total ? static_cast<double>(near) / total : 0.0;
}

}  // namespace

TEST(Silhouette, MaskAndEdgesOfASphere) {
  const Mesh sphere = test::make_icosphere(4, 1.0f);
  OrbitView view;
  view.projection = Projection::Orthographic;
  const Camera cam = orbit_camera(view, sphere.center, sphere.radius, sphere.V, 256, 256);
  const cv::Mat mask = silhouette_mask(sphere, cam);
  // A disc: its area and its edge's length match the projected radius.
  const double r = std::sqrt(cv::countNonZero(mask) / CV_PI);
  const int edge = cv::countNonZero(silhouette_edges(mask));
  EXPECT_GT(r, 100.0);
  EXPECT_NEAR(edge, 4.0 * std::sqrt(2.0) * r, 0.05 * edge);  // a digital circle's 8-connected ring
  // A circle on the edge is outside; a small one inside the disc is inside.
  Polyline2D ring, inner;
  for (int k = 0; k < 200; ++k) {
    const float a = static_cast<float>(k) * 2.0f * static_cast<float>(CV_PI) / 200.0f;
    ring.points.emplace_back(128.0f + static_cast<float>(r) * std::cos(a),
                             128.0f + static_cast<float>(r) * std::sin(a));
    inner.points.emplace_back(128.0f + 30.0f * std::cos(a), 128.0f + 30.0f * std::sin(a));
  }
  const auto regions = classify_regions({ring, inner}, mask);
  EXPECT_EQ(regions[0], Region::Outside);
  EXPECT_EQ(regions[1], Region::Inside);
}

TEST(Silhouette, BunnysDefaultPicksTraceItsSilhouette) {
  const Mesh bunny = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  const Curvature curv = compute_curvature(bunny);
  const Camera cam = orbit_camera(OrbitView{}, bunny.center, bunny.radius, bunny.V, 1024, 1024);
  const Simplifier simplifier(std::filesystem::path(SUIBOKU_MODELS_DIR) / "simplifier.onnx");
  const PaintResult r = paint(bunny, curv, cam, PaintOptions{}, &simplifier);
  const double coverage = silhouette_coverage(r, 2.0f);
  RecordProperty("silhouette_coverage", std::to_string(coverage));
  std::cout << "silhouette pixels within 2 px of a picked stroke: " << coverage << '\n';
  EXPECT_GE(coverage, 0.95);
  // The outside strokes are all picked, and some inside ones (SCs, ridges); at detail 0 the
  // outside ones only: the others wait for the artist.
  std::size_t inside_picked = 0;
  for (std::size_t i = 0; i < r.strokes.strokes.size(); ++i) {
    if (r.regions[i] == Region::Outside) {
      EXPECT_TRUE(r.strokes.strokes[i].picked);
    }
    inside_picked += r.regions[i] == Region::Inside && r.strokes.strokes[i].picked;
  }
  EXPECT_GE(inside_picked, 3u);
  EXPECT_GT(r.strokes.strokes.size(), r.strokes.num_picked());
  PaintOptions outline;
  outline.selection.detail = 0.0f;
  const PaintResult o = paint(bunny, curv, cam, outline, &simplifier);
  for (std::size_t i = 0; i < o.strokes.strokes.size(); ++i)
    EXPECT_EQ(o.strokes.strokes[i].picked, o.regions[i] == Region::Outside);
  // Without the simplifier, explicitly, the rough drawing itself is vectorized.
  PaintOptions none;
  none.simplifier = SimplifierMode::None;
  EXPECT_GE(silhouette_coverage(paint(bunny, curv, cam, none, nullptr), 2.0f), 0.9);
  PaintOptions neural;
  EXPECT_THROW(paint(bunny, curv, cam, neural, nullptr), Error);
}

TEST(Silhouette, NoPinholesBetweenTheTrianglesOfAClosedMesh) {
  // Two triangles that share an edge compute its crossings identically, so no pixel centre falls
  // through both: a closed mesh's mask has no one-pixel holes (the bunny had 114 in the default
  // view before). (From above, at elevation 20°, one real gap between ear and head shows.)
  const Mesh bunny = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  for (const double azimuth : {0.0, 70.0, 200.0}) {
    OrbitView view;
    view.azimuth_deg = azimuth;
    view.elevation_deg = azimuth == 0.0 ? 0.0 : 20.0;
    const cv::Mat mask =
        silhouette_mask(bunny, orbit_camera(view, bunny.center, bunny.radius, bunny.V, 1024, 1024));
    int pinholes = 0;
    for (int y = 1; y + 1 < mask.rows; ++y)
      for (int x = 1; x + 1 < mask.cols; ++x)
        pinholes += !mask.at<uchar>(y, x) && mask.at<uchar>(y - 1, x) && mask.at<uchar>(y + 1, x) &&
                    mask.at<uchar>(y, x - 1) && mask.at<uchar>(y, x + 1);
    EXPECT_EQ(pinholes, 0) << "azimuth " << azimuth;
  }
}
