#include "core/ink/painting_svg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

namespace {

BrushStroke straight(std::uint64_t id, InkStyle ink) {
  BrushStroke b;
  b.id = id;
  b.style.ink = ink;
  for (int i = 0; i <= 20; ++i) {
    b.centre_mm.emplace_back(20.0f + 2.0f * i, 30.0f + 10.0f * static_cast<float>(id));
    b.width_mm.push_back(4.0f);
    b.tone.push_back(0.8f);
    if (ink == InkStyle::Kasure) b.dryness.push_back(0.02f * i);
  }
  return b;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(PaintingSvg, OnePathPerStrokeAtTheSizeOfThePaper) {
  PaintingOptions o;
  o.paper = {210.0f, 148.0f, 10.0f};
  const std::vector<BrushStroke> strokes{straight(1, InkStyle::NoutanGradient),
                                         straight(2, InkStyle::Kasure),
                                         straight(3, InkStyle::NoutanThick)};
  const std::string svg = painting_to_svg(strokes, o);
  EXPECT_NE(svg.find("width=\"210.000mm\""), std::string::npos) << svg.substr(0, 300);
  EXPECT_NE(svg.find("height=\"148.000mm\""), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 210.000 148.000\""), std::string::npos);
  EXPECT_EQ(count(svg, "<path"), 3u);
  EXPECT_GE(count(svg, "Gradient"), 1u);  // the Noutan gradient
  const test::TempDir dir;
  const auto file = dir.file("p.svg");
  save_painting_svg(file, strokes, o);
  EXPECT_EQ(test::read_text(file), svg);
  EXPECT_THROW(save_painting_svg(dir.file("none/p.svg"), strokes, o), Error);
}

TEST(PaintingSvg, TheOutlineSweepsTheWidthAroundTheCentreLine) {
  const BrushStroke b = straight(0, InkStyle::NoutanThick);  // y = 30, 4 mm wide
  const std::vector<Eigen::Vector2f> outline = stroke_outline(b, 0.8f);
  ASSERT_GE(outline.size(), 2 * b.centre_mm.size());
  float lo = 1e9f, hi = -1e9f;
  for (const auto& p : outline) {
    lo = std::min(lo, p.y());
    hi = std::max(hi, p.y());
    EXPECT_LE(std::abs(p.y() - 30.0f), 2.0f + 1e-4f);
  }
  EXPECT_NEAR(lo, 28.0f, 1e-3f);
  EXPECT_NEAR(hi, 32.0f, 1e-3f);
  EXPECT_LT(outline.front().x(), b.centre_mm.front().x());  // the droplet's tail comes first
}
