#include "core/vectorize/vectorize.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"

using namespace suiboku;

namespace {

cv::Mat paper(int w = 512, int h = 512) {
  return cv::Mat(h, w, CV_8UC1, cv::Scalar(255));
}

float distance_to(const Polyline2D& line, const Eigen::Vector2f& p) {
  float best = 1e9f;
  for (const auto& q : line.points) best = std::min(best, (q - p).norm());
  return best;
}

bool has_end_near(const Polyline2D& line, const Eigen::Vector2f& p, float tol) {
  return (line.points.front() - p).norm() < tol || (line.points.back() - p).norm() < tol;
}

}  // namespace

TEST(Vectorize, SquareOutlineSplitsAtItsFourCorners) {
  cv::Mat img = paper();
  cv::rectangle(img, {100, 120}, {400, 420}, 0, 3);
  const auto lines = vectorize(img);
  ASSERT_EQ(lines.size(), 4u);
  const std::vector<Eigen::Vector2f> corners{
      {100.5f, 120.5f}, {400.5f, 120.5f}, {400.5f, 420.5f}, {100.5f, 420.5f}};
  for (const auto& line : lines) {
    EXPECT_FALSE(line.closed);
    // Each side ends at two corners and is about 300 px long.
    int ends_at_corner = 0;
    for (const auto& c : corners) ends_at_corner += has_end_near(line, c, 4.0f);
    EXPECT_EQ(ends_at_corner, 2);
    EXPECT_NEAR(polyline_length(line), 300.0f, 8.0f);
  }
}

TEST(Vectorize, CircleIsOneClosedUnsplitCurve) {
  for (const int radius : {40, 120, 220}) {
    cv::Mat img = paper();
    cv::circle(img, {256, 256}, radius, 0, 3, cv::LINE_AA);
    const auto lines = vectorize(img);
    ASSERT_EQ(lines.size(), 1u) << "radius " << radius;
    EXPECT_TRUE(lines[0].closed);
    for (const auto& p : lines[0].points)
      EXPECT_NEAR((p - Eigen::Vector2f(256.5f, 256.5f)).norm(), radius, 1.5f);
  }
}

TEST(Vectorize, TJunctionIsSplitIntoThree) {
  cv::Mat img = paper();
  cv::line(img, {60, 200}, {450, 200}, 0, 3);
  cv::line(img, {255, 200}, {255, 460}, 0, 3);
  const auto lines = vectorize(img);
  ASSERT_EQ(lines.size(), 3u);
  const Eigen::Vector2f junction(255.5f, 200.5f);
  for (const auto& line : lines) EXPECT_TRUE(has_end_near(line, junction, 4.0f));
  std::vector<float> lengths;
  for (const auto& line : lines) lengths.push_back(polyline_length(line));
  std::sort(lengths.begin(), lengths.end());
  EXPECT_NEAR(lengths[0], 195.0f, 6.0f);  // the two arms of the bar
  EXPECT_NEAR(lengths[1], 195.0f, 6.0f);
  EXPECT_NEAR(lengths[2], 260.0f, 6.0f);  // the stem
}

TEST(Vectorize, FewerOrEqualPolylinesAsMuGrows) {
  // A wavy curve, a polygon with blunt and sharp corners, a spiral: corners of every strength.
  cv::Mat img = paper(800, 600);
  std::vector<cv::Point> wave, spiral;
  for (int x = 30; x < 770; x += 2)
    wave.emplace_back(x, static_cast<int>(120 + 50 * std::sin(x / 40.0) + 20 * std::sin(x / 9.0)));
  for (double t = 0; t < 18; t += 0.02)
    spiral.emplace_back(static_cast<int>(600 + 9 * t * std::cos(t)),
                        static_cast<int>(400 + 9 * t * std::sin(t)));
  cv::polylines(img, wave, false, 0, 3, cv::LINE_AA);
  cv::polylines(img, spiral, false, 0, 3, cv::LINE_AA);
  const std::vector<cv::Point> polygon{{60, 300},  {200, 260}, {330, 330}, {300, 480},
                                       {250, 420}, {120, 560}, {40, 450}};
  cv::polylines(img, polygon, true, 0, 3, cv::LINE_AA);
  const Vectorization v(img);
  std::size_t previous = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> counts;
  for (float mu = 20.0f; mu <= 400.0f; mu += 10.0f) {
    const std::size_t n = v.split(mu).size();
    EXPECT_LE(n, previous) << "mu " << mu;
    previous = n;
    counts.push_back(n);
  }
  // And μ matters: small μ cuts far more than large μ.
  EXPECT_GT(counts.front(), counts.back() + 10);
  // At the default μ the heptagon is cut at its seven vertices, and only there.
  int heptagon_sides = 0;
  for (const Polyline2D& line : v.split(160.0f)) {
    const auto at_vertex = [&](const Eigen::Vector2f& p) {
      return std::any_of(polygon.begin(), polygon.end(), [&](const cv::Point& q) {
        return (p - Eigen::Vector2f(q.x + 0.5f, q.y + 0.5f)).norm() < 5.0f;
      });
    };
    const bool on_heptagon = line.points.front().y() > 250.0f && line.points.front().x() < 340.0f;
    if (!on_heptagon) continue;
    ++heptagon_sides;
    EXPECT_TRUE(at_vertex(line.points.front()) && at_vertex(line.points.back()));
  }
  EXPECT_EQ(heptagon_sides, 7);
}

TEST(Vectorize, ShortSpecksAreDroppedAndSpursPruned) {
  cv::Mat img = paper();
  cv::circle(img, {100, 100}, 2, 0, -1);        // a speck
  cv::line(img, {50, 300}, {450, 300}, 0, 3);   // a line …
  cv::line(img, {250, 300}, {253, 295}, 0, 2);  // … with a tiny bump on it
  VectorizeOptions options;
  const auto lines = vectorize(img, options);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(polyline_length(lines[0]), 400.0f, 6.0f);
  EXPECT_LT(distance_to(lines[0], {250.5f, 300.5f}), 3.0f);
}

TEST(Vectorize, SplittingIsDeterministicAndRejectsBadImages) {
  cv::Mat img = paper();
  cv::ellipse(img, {256, 256}, {200, 90}, 10, 0, 360, 0, 3);
  cv::rectangle(img, {40, 40}, {140, 120}, 0, 3);
  EXPECT_EQ(vectorize(img), vectorize(img));
  EXPECT_THROW(vectorize(cv::Mat()), Error);
  EXPECT_THROW(vectorize(cv::Mat(10, 10, CV_32FC1)), Error);
  EXPECT_TRUE(vectorize(paper()).empty());
}
