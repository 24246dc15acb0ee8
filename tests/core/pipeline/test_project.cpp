#include "core/pipeline/project.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "core/io/file_hash.hpp"
#include "core/strokes/stroke_edits.hpp"
#include "tests/support/projects.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using nlohmann::json;

namespace {

Project sample_project(const test::TempDir& dir) {
  Project p = test::project_over_triangle(dir);
  OrbitView view;
  view.azimuth_deg = 30;
  p.orbit = view;
  p.pan = {0.125, -0.0625};
  p.zoom = 1.75;
  p.camera.width = 640;
  p.camera.height = 480;
  p.camera.focal_px = 900.0;
  p.camera.principal_px = {320.0, 240.0};
  p.simplifier_model = "models/simplifier.onnx";
  p.options.vectorize.mu = 80.0f;
  p.options.lines.sc_threshold = 0.02f;
  p.options.simplifier_threshold = 0.55f;
  p.options.pick = DefaultPick::All;
  p.options.style = {InkStyle::Kasure, 5.0f / 12.0f, 2.5f};
  p.polylines = {{{{1.5f, 2.25f}, {3.0f, 4.0f}, {5.0f, 7.0f}}, false},
                 {{{10.f, 10.f}, {20.f, 10.f}, {15.f, 20.f}}, true}};
  p.strokes = make_strokes(p.polylines, {Region::Outside, Region::Inside}, DefaultPick::Outside);
  apply(p.strokes, edit_insert(p.strokes, {{{0.1f, 0.2f}, {0.3f, 0.4f}}, false}));
  return p;
}

std::string expect_load_error(const test::TempDir& dir, const std::string& text) {
  const auto file = dir.write("bad.suiboku", text);
  try {
    load_project(file);
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "loaded: " << text.substr(0, 200);
  return "";
}

}  // namespace

TEST(Project, SavesAndLoadsEveryField) {
  const test::TempDir dir;
  const Project p = sample_project(dir);
  const auto file = dir.file("painting.suiboku");
  save_project(file, p);
  const LoadedProject loaded = load_project(file);
  EXPECT_TRUE(loaded.warnings.empty());
  const Project& q = loaded.project;
  EXPECT_EQ(std::filesystem::weakly_canonical(q.mesh_path),
            std::filesystem::weakly_canonical(p.mesh_path));
  EXPECT_EQ(q.mesh_sha256, p.mesh_sha256);
  EXPECT_EQ(q.camera.width, 640);
  EXPECT_EQ(q.camera.focal_px, 900.0);
  ASSERT_TRUE(q.orbit.has_value());
  EXPECT_EQ(q.orbit->azimuth_deg, 30.0);
  EXPECT_EQ(q.pan, p.pan);  // the model view's pan and zoom
  EXPECT_EQ(q.zoom, 1.75);
  EXPECT_EQ(loaded.mesh.status, MeshStatus::Found);
  EXPECT_EQ(q.simplifier_model, p.simplifier_model);
  EXPECT_EQ(q.options.vectorize.mu, 80.0f);
  EXPECT_EQ(q.options.lines.sc_threshold, 0.02f);
  EXPECT_EQ(q.options.simplifier_threshold, std::optional<float>(0.55f));
  EXPECT_EQ(q.options.pick, DefaultPick::All);
  EXPECT_EQ(q.options.style, p.options.style);
  EXPECT_EQ(q.polylines, p.polylines);
  EXPECT_EQ(q.strokes, p.strokes);
  // Stored relative to the project's folder, so the folder can move.
  const json j = json::parse(test::read_text(file));
  EXPECT_EQ(j["mesh"]["path"], "mesh.obj");
  EXPECT_EQ(j["suiboku_project"], 1);
  // Saving again gives the same bytes.
  save_project(dir.file("again.suiboku"), q);
  EXPECT_EQ(test::read_text(dir.file("again.suiboku")), test::read_text(file));
}

TEST(Project, ChangedOrMissingMeshIsAWarningNamingBothHashes) {
  const test::TempDir dir;
  const Project p = sample_project(dir);
  const auto file = dir.file("p.suiboku");
  save_project(file, p);
  dir.write("mesh.obj", "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n");
  const LoadedProject changed = load_project(file);
  ASSERT_EQ(changed.warnings.size(), 1u);
  const std::string& w = changed.warnings[0];
  EXPECT_NE(w.find(p.mesh_sha256), std::string::npos) << w;
  EXPECT_NE(w.find(sha256_file(dir.file("mesh.obj"))), std::string::npos) << w;
  EXPECT_NE(w.find("mesh.sha256"), std::string::npos) << w;
  std::filesystem::remove(dir.file("mesh.obj"));
  EXPECT_EQ(changed.mesh.status, MeshStatus::Changed);
  const LoadedProject missing = load_project(file);
  EXPECT_EQ(missing.mesh.status, MeshStatus::Missing);
  ASSERT_EQ(missing.warnings.size(), 1u);
  EXPECT_NE(missing.warnings[0].find("missing"), std::string::npos);
}

TEST(Project, OlderProjectsWithoutTheViewReadAsTheFramedView) {
  const test::TempDir dir;
  save_project(dir.file("p.suiboku"), sample_project(dir));
  json j = json::parse(test::read_text(dir.file("p.suiboku")));
  ASSERT_TRUE(j.contains("view"));
  j.erase("view");
  const Project q = load_project(dir.write("old.suiboku", j.dump())).project;
  EXPECT_EQ(q.pan, Eigen::Vector2d::Zero());
  EXPECT_EQ(q.zoom, 1.0);
}

// A mesh outside the project's folder is stored absolute with its relative path beside it: the
// two moved together are found again, relative to the project first.
TEST(Project, AMeshMovedAlongWithItsProjectIsFoundRelativeToTheProject) {
  const test::TempDir dir;
  namespace fs = std::filesystem;
  fs::create_directories(dir.file("a/models"));
  fs::create_directories(dir.file("a/projects"));
  const std::string mesh_text = test::kTriangleObj;
  const auto mesh = dir.write("a/models/m.obj", mesh_text);
  Project p = sample_project(dir);
  p.mesh_path = mesh;
  p.mesh_sha256 = sha256_file(mesh);
  save_project(dir.file("a/projects/p.suiboku"), p);
  const json j = json::parse(test::read_text(dir.file("a/projects/p.suiboku")));
  EXPECT_EQ(j["mesh"]["relative_path"], "../models/m.obj");
  EXPECT_TRUE(fs::path(j["mesh"]["path"].get<std::string>()).is_absolute());
  fs::rename(dir.file("a"), dir.file("b"));
  const LoadedProject moved = load_project(dir.file("b/projects/p.suiboku"));
  EXPECT_EQ(moved.mesh.status, MeshStatus::Found);
  EXPECT_TRUE(moved.warnings.empty());
  EXPECT_EQ(fs::weakly_canonical(moved.project.mesh_path),
            fs::weakly_canonical(dir.file("b/models/m.obj")));
  // The project alone, its mesh beside it: found by the file name.
  fs::rename(dir.file("b/models/m.obj"), dir.file("b/projects/m.obj"));
  const LoadedProject beside = load_project(dir.file("b/projects/p.suiboku"));
  EXPECT_EQ(beside.mesh.status, MeshStatus::Found);
  EXPECT_EQ(beside.project.mesh_path.filename(), "m.obj");
  // A changed copy at the relative path loses to the recorded one beside the project.
  dir.write("b/models/m.obj", "v 0 0 0\nv 3 0 0\nv 0 1 0\nf 1 2 3\n");
  const LoadedProject preferred = load_project(dir.file("b/projects/p.suiboku"));
  EXPECT_EQ(preferred.mesh.status, MeshStatus::Found);
  EXPECT_EQ(fs::weakly_canonical(preferred.project.mesh_path),
            fs::weakly_canonical(dir.file("b/projects/m.obj")));
  // Only the changed one left: Changed, with a warning naming it.
  fs::remove(dir.file("b/projects/m.obj"));
  const LoadedProject changed = load_project(dir.file("b/projects/p.suiboku"));
  EXPECT_EQ(changed.mesh.status, MeshStatus::Changed);
  EXPECT_NE(changed.mesh.warning.find("m.obj"), std::string::npos) << changed.mesh.warning;
  EXPECT_EQ(changed.warnings, std::vector<std::string>{changed.mesh.warning});
  // A mesh the user locates is checked the same way.
  const auto copy = dir.write("elsewhere.obj", mesh_text);
  EXPECT_EQ(check_project_mesh(dir.file("p"), copy, p.mesh_sha256).status, MeshStatus::Found);
  const MeshCheck gone = check_project_mesh(dir.file("p"), dir.file("none.obj"), p.mesh_sha256);
  EXPECT_EQ(gone.status, MeshStatus::Missing);
  EXPECT_NE(gone.warning.find("none.obj"), std::string::npos);
}

TEST(Project, MalformedFilesAreErrorsNamingTheField) {
  const test::TempDir dir;
  const Project p = sample_project(dir);
  save_project(dir.file("good.suiboku"), p);
  const json good = json::parse(test::read_text(dir.file("good.suiboku")));
  const auto with = [&](auto change) {
    json j = good;
    change(j);
    return j.dump();
  };
  struct Case {
    std::string text, field, what;
  };
  const std::vector<Case> cases{
      {"{ not json", "not valid JSON", ""},
      {"[1, 2]", "(document)", "object"},
      {with([](json& j) { j["suiboku_project"] = 2; }), "suiboku_project", "newer"},
      {with([](json& j) { j.erase("suiboku_project"); }), "suiboku_project", "missing"},
      {with([](json& j) { j["suiboku_project"] = "1"; }), "suiboku_project", "integer"},
      {with([](json& j) { j["mesh"].erase("sha256"); }), "mesh.sha256", "missing"},
      {with([](json& j) { j["mesh"]["sha256"] = "xyz"; }), "mesh.sha256", "hex"},
      {with([](json& j) { j["mesh"]["path"] = 3; }), "mesh.path", "string"},
      {with([](json& j) { j["mesh"]["relative_path"] = "/abs.ply"; }), "mesh.relative_path",
       "relative"},
      {with([](json& j) { j["view"]["zoom"] = 100; }), "view.zoom", "lie in"},
      {with([](json& j) { j["view"]["pan"] = {0.5}; }), "view.pan", "two numbers"},
      {with([](json& j) {
         j["view"]["pan"] = {1e300, 0};
       }),
       "view.pan", "finite"},
      {with([](json& j) { j["camera"].erase("focal_px"); }), "camera", "focal_px"},
      {with([](json& j) { j["options"]["vectorize"]["mu"] = "high"; }), "options.vectorize.mu",
       "number"},
      {with([](json& j) { j["options"]["vectorize"]["mu"] = -5; }), "options.vectorize.mu",
       "lie in"},
      {with([](json& j) { j["options"]["lines"].erase("sc_threshold"); }),
       "options.lines.sc_threshold", "missing"},
      {with([](json& j) {
         j["options"]["lines"]["types"] = {"oc", "hatching"};
       }),
       "options.lines.types", "oc, sc"},
      {with([](json& j) { j["options"]["simplifier"]["mode"] = "magic"; }),
       "options.simplifier.mode", "neural, none"},
      {with([](json& j) { j["options"]["pick"] = true; }), "options.pick", "string"},
      {with([](json& j) { j["options"]["thickness"]["t_min"] = 30; }), "options.thickness.t_min",
       "t_max"},
      {with([](json& j) { j["polylines"][0]["points"][1] = {1}; }), "polylines[0].points[1]",
       "pair"},
      {with([](json& j) { j["polylines"][1].erase("closed"); }), "polylines[1].closed", "missing"},
      {with([](json& j) { j["strokes"]["items"][0]["region"] = "middle"; }),
       "strokes.items[0].region", "outside, inside"},
      {with([](json& j) { j["strokes"]["items"][1]["id"] = 1; }), "strokes.items[1].id",
       "another stroke"},
      {with([](json& j) { j["strokes"]["items"][0]["dipped_ratio"] = 0.9; }),
       "strokes.items[0].dipped_ratio", "lie in"},
      {with([](json& j) { j["strokes"]["items"][2]["points"] = json::array(); }),
       "strokes.items[2].points", "at least one"},
      {with([](json& j) { j["strokes"]["next_id"] = 2; }), "strokes.next_id", "exceed"},
      {with([](json& j) { j["strokes"]["items"][0]["points"][0][0] = "x"; }),
       "strokes.items[0].points[0]", "pair"},
      // The published ranges (core/ink/paper.hpp, core/vectorize/polyline_joining.hpp).
      {with([](json& j) { j["painting"]["paper"]["width_mm"] = 9.5; }), "painting.paper.width_mm",
       "lie in"},
      {with([](json& j) { j["painting"]["paper"]["height_mm"] = 5001; }),
       "painting.paper.height_mm", "lie in"},
      {with([](json& j) { j["painting"]["paper"]["margin_mm"] = -1; }), "painting.paper.margin_mm",
       "lie in"},
      {with([](json& j) { j["options"]["painter"]["join_max_gap_px"] = 1001; }),
       "options.painter.join_max_gap_px", "lie in"},
      {with([](json& j) { j["options"]["painter"]["inner_max_turn_deg"] = 181; }),
       "options.painter.inner_max_turn_deg", "lie in"},
  };
  for (const Case& c : cases) {
    const std::string msg = expect_load_error(dir, c.text);
    EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
  }
  // Not a file at all.
  EXPECT_THROW(load_project(dir.file("nothing.suiboku")), Error);
  EXPECT_THROW(load_project(dir.path()), Error);
}

TEST(Project, SaveIsAtomicAndLeavesNoTemporary) {
  const test::TempDir dir;
  const Project p = sample_project(dir);
  const auto file = dir.file("p.suiboku");
  save_project(file, p);
  const std::string first = test::read_text(file);
  // A save into a missing folder fails and leaves the folder without a stray file.
  EXPECT_THROW(save_project(dir.file("no/such/dir.suiboku"), p), Error);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 2u);  // mesh.obj, p.suiboku
  EXPECT_EQ(test::read_text(file), first);
}

TEST(FileHash, MatchesTheKnownSha256Vectors) {
  // FIPS 180-2 test vectors.
  EXPECT_EQ(sha256_bytes("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_bytes(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const test::TempDir dir;
  EXPECT_EQ(sha256_file(dir.write("abc", "abc")), sha256_bytes("abc"));
  EXPECT_THROW(sha256_file(dir.file("missing")), Error);
}
