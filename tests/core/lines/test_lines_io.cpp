#include "core/lines/lines_io.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "core/base/error.hpp"
#include "core/view/camera_io.hpp"
#include "tests/support/line_sets.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using nlohmann::json;
using test::image_polyline;

namespace {

// A drawing with every feature the writers must keep: three types, a loop, a hidden piece, faded
// strengths, world points off the image plane and coordinates with more digits than two.
LineSet sample_lines() {
  LineSet set;
  Polyline oc = image_polyline(LineType::Contour, {{10.2f, 20.5f}, {30, 20.5f}, {30, 40}}, true);
  oc.points = {{0.1f, -0.2f, 1.5f}, {0.3f, -0.2f, 1.25f}, {0.3f, 0.4f, 1.0f}};
  Polyline sc = image_polyline(LineType::Suggestive, {{50, 60}, {70, 80.333f}});
  sc.strength = {0.25f, 0.75f};
  Polyline hidden = image_polyline(LineType::Crease, {{1, 2}, {3, 4}});
  hidden.visible = false;
  set.polylines = {oc, sc, hidden};
  return set;
}

Camera sample_camera() {
  Camera c;
  c.world_to_camera.topRightCorner<3, 1>() = Eigen::Vector3d(0.5, -0.25, 6.0);
  c.focal_px = 812.5;
  c.principal_px = {160.0, 120.0};
  c.width = 320;
  c.height = 240;
  return c;
}

// The documented form read back by hand: the polylines as they were written.
LineSet lines_from_json(const json& j) {
  LineSet set;
  for (const json& p : j.at("polylines")) {
    Polyline line;
    line.type = *parse_line_type(p.at("type").get<std::string>());
    line.visible = p.at("visible");
    line.closed = p.at("closed");
    for (const json& q : p.at("points_2d")) line.image.emplace_back(q.at(0), q.at(1));
    for (const json& q : p.at("points_3d")) line.points.emplace_back(q.at(0), q.at(1), q.at(2));
    for (const json& s : p.at("strength")) line.strength.push_back(s);
    set.polylines.push_back(line);
  }
  return set;
}

}  // namespace

TEST(LinesIo, JsonKeepsEveryPolylineTheCameraAndTheMesh) {
  const LineSet lines = sample_lines();
  const json j = json::parse(lines_to_json(lines, sample_camera(), {"models/bunny.ply", 0.0125f}));
  EXPECT_EQ(j.at("suiboku_lines"), 1);
  EXPECT_EQ(j.at("mesh"), "models/bunny.ply");
  EXPECT_FLOAT_EQ(j.at("feature_size").get<float>(), 0.0125f);
  const LineSet back = lines_from_json(j);
  ASSERT_EQ(back.polylines.size(), lines.polylines.size());  // the hidden piece too
  for (std::size_t i = 0; i < lines.polylines.size(); ++i) {
    const Polyline &a = lines.polylines[i], &b = back.polylines[i];
    EXPECT_EQ(a.type, b.type) << i;
    EXPECT_EQ(a.visible, b.visible) << i;
    EXPECT_EQ(a.closed, b.closed) << i;
    EXPECT_EQ(a.image, b.image) << i;  // exactly: floats are written to round-trip
    EXPECT_EQ(a.points, b.points) << i;
    EXPECT_EQ(a.strength, b.strength) << i;
  }
  // The camera is a camera file's, and reads back as the same camera.
  const CameraFile camera = parse_camera_json(j.at("camera").dump(), "lines.json");
  ASSERT_TRUE(camera.camera.has_value());
  EXPECT_TRUE(camera.camera->world_to_camera.isApprox(sample_camera().world_to_camera));
  EXPECT_EQ(camera.camera->focal_px, 812.5);
  EXPECT_EQ(camera.camera->width, 320);
  EXPECT_EQ(camera.camera->height, 240);
}

TEST(LinesIo, SvgDrawsTheVisibleLinesPerTypeWithTheirWidthsAndFade) {
  RasterOptions options;
  options.width_px = {3.0f, 1.5f, 2.0f, 2.0f, 4.25f};
  const std::string svg = lines_to_svg(sample_lines(), 320, 240, options);
  EXPECT_NE(svg.find("width=\"320\" height=\"240\" viewBox=\"0 0 320 240\""), std::string::npos);
  // One group per type, in enum order, each with its width.
  const std::regex group(R"re(<g id="(\w+)"[^>]* stroke-width="([\d.]+)")re");
  std::vector<std::pair<std::string, std::string>> groups;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), group); it != std::sregex_iterator();
       ++it)
    groups.emplace_back((*it)[1], (*it)[2]);
  EXPECT_EQ(groups, (std::vector<std::pair<std::string, std::string>>{{"oc", "3.00"},
                                                                      {"sc", "1.50"},
                                                                      {"ar", "2.00"},
                                                                      {"boundary", "2.00"},
                                                                      {"crease", "4.25"}}));
  // The loop is a polygon, the SC a polyline at its mean strength; the hidden crease is not drawn.
  EXPECT_NE(
      svg.find("<polygon stroke-opacity=\"1.000\" points=\"10.20,20.50 30.00,20.50 30.00,40.00\""),
      std::string::npos)
      << svg;
  EXPECT_NE(svg.find("<polyline stroke-opacity=\"0.500\" points=\"50.00,60.00 70.00,80.33\""),
            std::string::npos)
      << svg;
  EXPECT_EQ(svg.find("1.00,2.00"), std::string::npos);
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

TEST(LinesIo, SavedFilesHoldTheTextAndAMissingFolderIsAnErrorNamingTheFile) {
  const test::TempDir dir;
  const LineSet lines = sample_lines();
  const LineDrawingInfo info{"m.obj", 1.0f};
  save_lines_json(dir.file("l.json"), lines, sample_camera(), info);
  save_lines_svg(dir.file("l.svg"), lines, 320, 240, {});
  EXPECT_EQ(test::read_text(dir.file("l.json")), lines_to_json(lines, sample_camera(), info));
  EXPECT_EQ(test::read_text(dir.file("l.svg")), lines_to_svg(lines, 320, 240, {}));
  const auto missing = dir.file("no/such/folder/l.json");
  try {
    save_lines_json(missing, lines, sample_camera(), info);
    FAIL() << "wrote into a missing folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(save_lines_svg(dir.path(), lines, 320, 240, {}), Error);  // a folder, not a file
  EXPECT_FALSE(std::filesystem::exists(missing));
}
