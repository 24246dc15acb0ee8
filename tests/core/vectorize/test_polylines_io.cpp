#include "core/vectorize/polylines_io.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

namespace {

// An open L and a closed triangle, at pixel centres (x + 0.5) and off them.
std::vector<Polyline2D> sample() {
  return {{{{20.5f, 20.5f}, {80.5f, 20.5f}, {80.5f, 70.5f}}, false},
          {{{30.25f, 90.0f}, {60.0f, 110.75f}, {30.25f, 110.75f}}, true}};
}

cv::Vec3b at(const cv::Mat& img, int x, int y) {
  return img.at<cv::Vec3b>(y, x);
}
int darkness(const cv::Vec3b& c) {
  return 3 * 255 - c[0] - c[1] - c[2];
}

}  // namespace

TEST(PolylinesIo, JsonHoldsTheSizeMuAndEveryPointExactly) {
  const auto lines = sample();
  const nlohmann::json j = nlohmann::json::parse(polylines_to_json(lines, 320, 240, 160.0f));
  EXPECT_EQ(j.at("suiboku_polylines"), 1);
  EXPECT_EQ(j.at("width"), 320);
  EXPECT_EQ(j.at("height"), 240);
  EXPECT_EQ(j.at("mu"), 160.0);
  ASSERT_EQ(j.at("polylines").size(), 2u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const nlohmann::json& p = j.at("polylines")[i];
    EXPECT_EQ(p.at("closed"), lines[i].closed);
    Polyline2D back;
    back.closed = p.at("closed");
    for (const auto& q : p.at("points")) back.points.emplace_back(q.at(0), q.at(1));
    EXPECT_EQ(back, lines[i]);  // floats are written to read back the same
  }
  EXPECT_TRUE(nlohmann::json::parse(polylines_to_json({}, 8, 8, 80.0f)).at("polylines").empty());
}

TEST(PolylinesIo, SavingWritesTheJsonOrNamesTheFileItCannotWrite) {
  const test::TempDir dir;
  save_polylines_json(dir.file("p.json"), sample(), 320, 240, 80.0f);
  EXPECT_EQ(test::read_text(dir.file("p.json")), polylines_to_json(sample(), 320, 240, 80.0f));
  const auto missing = dir.file("absent/p.json");
  try {
    save_polylines_json(missing, sample(), 320, 240, 80.0f);
    FAIL() << "wrote into a missing folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
}

TEST(PolylinesIo, ThePreviewDrawsEachLineInItsOwnColourWithDarkEnds) {
  const auto lines = sample();
  const cv::Mat img = draw_polylines_coloured(lines, 120, 130);
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(img.size(), cv::Size(120, 130));
  EXPECT_EQ(at(img, 5, 5), cv::Vec3b(255, 255, 255));  // white paper away from the lines
  // Point (x + 0.5, y + 0.5) is pixel (x, y): the L's middle of its top side, its corner.
  const cv::Vec3b l_colour = at(img, 50, 20), triangle_colour = at(img, 30, 100);
  EXPECT_GT(darkness(l_colour), 100);
  EXPECT_GT(darkness(triangle_colour), 100);
  EXPECT_NE(l_colour, triangle_colour);  // the next hue
  EXPECT_GT(darkness(at(img, 80, 45)), 100);
  // The open L's ends are dark grey dots (40, 40, 40); the closed triangle has none.
  for (const cv::Vec3b& end : {at(img, 20, 20), at(img, 80, 70)})
    for (int c = 0; c < 3; ++c) EXPECT_LT(end[c], 80) << c;
  EXPECT_GT(at(img, 30, 90)[0] + at(img, 30, 90)[1] + at(img, 30, 90)[2], 3 * 80);
}

TEST(PolylinesIo, FadedLinesAreLightAndWithoutEndDots) {
  const auto lines = sample();
  const std::vector<bool> faded{true};  // only the first; a short list fades no more
  const cv::Mat plain = draw_polylines_coloured(lines, 120, 130);
  const cv::Mat light = draw_polylines_coloured(lines, 120, 130, &faded);
  EXPECT_LT(darkness(at(light, 50, 20)), darkness(at(plain, 50, 20)) / 2);
  EXPECT_GT(darkness(at(light, 50, 20)), 0);
  EXPECT_LT(darkness(at(light, 20, 20)), darkness(at(plain, 20, 20)) / 2);  // no dot
  EXPECT_EQ(at(light, 30, 100), at(plain, 30, 100));                        // not faded
  // An empty polyline draws nothing and keeps its colour's place in the sequence.
  std::vector<Polyline2D> with_empty{Polyline2D{}, lines[1]};
  const cv::Mat second = draw_polylines_coloured(with_empty, 120, 130);
  EXPECT_EQ(at(second, 30, 100), at(plain, 30, 100));
  EXPECT_EQ(cv::countNonZero(draw_polylines_coloured({}, 16, 16).reshape(1) != 255), 0);
}
