// suiboku-cli end to end: outputs, exit codes, error messages, nothing half-written.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>

#include "core/view/camera_io.hpp"
#include "tests/cli/cli_run.hpp"
#include "tests/support/mesh_files.hpp"
#include "tests/support/shapes.hpp"
#include "tests/support/sim_process.hpp"
#include "tests/support/temp_dir.hpp"

using suiboku::test::read_text;
using suiboku::test::TempDir;

namespace {

using suiboku::test::cli;
using suiboku::test::CliRun;

const std::string kBunny = std::string(SUIBOKU_MODELS_DIR) + "/bunny.ply";
const std::string kTeapot = std::string(SUIBOKU_MODELS_DIR) + "/teapot.ply";

}  // namespace

TEST(Cli, LinesWritesPngSvgAndJson) {
  TempDir dir;
  const auto png = dir.file("b.png"), svg = dir.file("b.svg"), json = dir.file("b.json");
  const CliRun r = cli("lines " + kBunny + " --azimuth 30 --elevation 10 --size 640x480 -o " +
                       png.string() + " --svg " + svg.string() + " --json " + json.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 640);
  EXPECT_EQ(img.rows, 480);
  EXPECT_EQ(img.type(), CV_8UC1);
  const double ink = 1.0 - cv::mean(img)[0] / 255.0;
  EXPECT_GT(ink, 0.005);  // some lines …
  EXPECT_LT(ink, 0.2);    // … on mostly white paper

  const auto j = nlohmann::json::parse(read_text(json));
  EXPECT_EQ(j["camera"]["width"], 640);
  ASSERT_GT(j["polylines"].size(), 10u);
  std::set<std::string> types;
  for (const auto& p : j["polylines"]) {
    types.insert(p["type"].get<std::string>());
    EXPECT_EQ(p["points_2d"].size(), p["points_3d"].size());
    EXPECT_EQ(p["points_2d"].size(), p["strength"].size());
    EXPECT_TRUE(p["visible"].is_boolean());
  }
  EXPECT_TRUE(types.count("oc") && types.count("sc") && types.count("ar"));
  // By another route: the 2-D points are the saved camera's projection of the 3-D points.
  const auto cam = suiboku::parse_camera_json(j["camera"].dump(), "json camera").camera;
  ASSERT_TRUE(cam.has_value());
  double worst = 0.0;
  for (const auto& p : j["polylines"])
    for (std::size_t i = 0; i < p["points_3d"].size(); ++i) {
      const Eigen::Vector3d x(p["points_3d"][i][0], p["points_3d"][i][1], p["points_3d"][i][2]);
      const Eigen::Vector2d q(p["points_2d"][i][0], p["points_2d"][i][1]);
      worst = std::max(worst, (cam->project(x) - q).norm());
    }
  EXPECT_LT(worst, 0.01);
  const std::string s = read_text(svg);
  EXPECT_NE(s.find("<svg"), std::string::npos);
  EXPECT_NE(s.find("<g id=\"oc\""), std::string::npos);
  EXPECT_NE(s.find("<polyline"), std::string::npos);
}

TEST(Cli, OutputIsByteIdenticalFromRunToRun) {
  TempDir dir;
  for (const char* name : {"1", "2"}) {
    const CliRun r =
        cli("lines " + kBunny + " --size 512 -o " + dir.file(std::string(name) + ".png").string() +
            " --json " + dir.file(std::string(name) + ".json").string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  EXPECT_EQ(read_text(dir.file("1.png")), read_text(dir.file("2.png")));
  EXPECT_EQ(read_text(dir.file("1.json")), read_text(dir.file("2.json")));
}

TEST(Cli, SavedCameraReproducesTheView) {
  TempDir dir;
  const auto cam = dir.file("cam.json");
  ASSERT_EQ(
      cli("lines " + kTeapot + " --azimuth 20 --elevation 25 --ortho --size 300 --save-camera " +
          cam.string() + " -o " + dir.file("a.png").string())
          .status,
      0);
  ASSERT_EQ(
      cli("lines " + kTeapot + " --camera " + cam.string() + " -o " + dir.file("b.png").string())
          .status,
      0);
  EXPECT_EQ(read_text(dir.file("a.png")), read_text(dir.file("b.png")));
  // The teapot is open: its rim and spout boundaries are drawn.
  ASSERT_EQ(cli("lines " + kTeapot + " --camera " + cam.string() + " --types boundary -o " +
                dir.file("c.png").string())
                .status,
            0);
  const cv::Mat c = cv::imread(dir.file("c.png").string(), cv::IMREAD_GRAYSCALE);
  EXPECT_GT(cv::countNonZero(c < 128), 100);
}

TEST(Cli, RenderWritesAShadedImage) {
  TempDir dir;
  const auto png = dir.file("s.png");
  const CliRun r = cli("render " + kBunny + " --size 256 -o " + png.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(img.at<unsigned char>(0, 0), 255);
  EXPECT_LT(img.at<unsigned char>(128, 128), 255);
}

TEST(Cli, SimplifyCleansALineDrawing) {
  TempDir dir;
  const auto rough = dir.file("rough.png"), clean = dir.file("clean.png");
  ASSERT_EQ(cli("lines " + kBunny + " --size 300x200 --types oc,sc,ar -o " + rough.string()).status,
            0);
  const CliRun r = cli("simplify " + rough.string() + " -o " + clean.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const cv::Mat a = cv::imread(rough.string(), cv::IMREAD_GRAYSCALE),
                b = cv::imread(clean.string(), cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(b.size(), a.size());
  EXPECT_EQ(cv::countNonZero((b != 0) & (b != 255)), 0);  // binary for the vectorizer
  EXPECT_GT(cv::countNonZero(b == 0), 100);               // it kept lines
}

TEST(Cli, VectorizeWritesPolylinesSplitAtCorners) {
  TempDir dir;
  // A square outline drawn by hand-written PGM: four sides come back.
  cv::Mat img(200, 240, CV_8UC1, cv::Scalar(255));
  for (int i = 40; i <= 200; ++i)
    for (int w = -1; w <= 1; ++w) {
      img.at<uchar>(30 + w, i) = img.at<uchar>(170 + w, i) = 0;
      if (i <= 170 && i >= 30) img.at<uchar>(i, 40 + w) = img.at<uchar>(i, 200 + w) = 0;
    }
  const auto in = dir.file("square.png");
  cv::imwrite(in.string(), img);
  const auto out = dir.file("square.json"), preview = dir.file("square_preview.png");
  const CliRun r = cli("vectorize " + in.string() + " --mu 160 -o " + out.string() + " --preview " +
                       preview.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 polylines"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(read_text(out));
  EXPECT_EQ(j["suiboku_polylines"], 1);
  EXPECT_EQ(j["width"], 240);
  EXPECT_EQ(j["polylines"].size(), 4u);
  EXPECT_EQ(cv::imread(preview.string()).size(), img.size());
}

TEST(Cli, PaintMakesAProjectThatInfoValidates) {
  TempDir dir;
  const auto project = dir.file("bunny.suiboku"), preview = dir.file("preview.png"),
             simplified = dir.file("simplified.png");
  const CliRun r =
      cli("paint " + kBunny + " --size 512 --mu 160 --detail 0 -o " + project.string() +
          " --preview " + preview.string() + " --simplified " + simplified.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(read_text(project));
  EXPECT_EQ(j["suiboku_project"], 1);
  EXPECT_EQ(j["options"]["vectorize"]["mu"], 160.0);
  EXPECT_EQ(j["camera"]["width"], 512);
  EXPECT_EQ(j["options"]["pick"], "auto");
  EXPECT_EQ(j["options"]["painter"]["detail"], 0.0);
  EXPECT_GT(j["polylines"].size(), 5u);
  std::size_t picked = 0, outside = 0;
  for (const auto& s : j["strokes"]["items"]) {
    picked += s["picked"].get<bool>();
    outside += s["region"] == "outside";
    EXPECT_EQ(s["picked"].get<bool>(), s["region"] == "outside");  // detail 0: the outline
  }
  EXPECT_GT(picked, 0u);
  EXPECT_EQ(picked, outside);
  const CliRun info = cli("info " + project.string());
  ASSERT_EQ(info.status, 0) << info.output;
  EXPECT_NE(info.output.find("strokes     " + std::to_string(j["strokes"]["items"].size()) + " (" +
                             std::to_string(picked) + " picked"),
            std::string::npos)
      << info.output;
  EXPECT_NE(info.output.find("painter     " + std::to_string(picked) + " picked (" +
                             std::to_string(outside) + " outside, 0 inside)"),
            std::string::npos)
      << info.output;
  EXPECT_NE(info.output.find("side-by-side pairs"), std::string::npos) << info.output;
  EXPECT_EQ(info.output.find("warning"), std::string::npos) << info.output;
  // --pick all and --simplifier none are explicit choices.
  const auto all = dir.file("all.suiboku");
  ASSERT_EQ(
      cli("paint " + kBunny + " --size 384 --pick all --simplifier none -o " + all.string()).status,
      0);
  const auto k = nlohmann::json::parse(read_text(all));
  EXPECT_EQ(k["options"]["simplifier"]["mode"], "none");
  EXPECT_EQ(k["simplifier_model"], "");
  for (const auto& s : k["strokes"]["items"]) EXPECT_TRUE(s["picked"].get<bool>());
  // info on a mesh.
  const CliRun mesh = cli("info " + kBunny);
  ASSERT_EQ(mesh.status, 0) << mesh.output;
  EXPECT_NE(mesh.output.find("faces       75408"), std::string::npos) << mesh.output;
  // The up axis paint would guess (the bunny is stored y-up: test_up_axis), with its supports.
  EXPECT_NE(mesh.output.find("up (auto)   y (base support y 0."), std::string::npos) << mesh.output;
  EXPECT_NE(mesh.output.find("oriented    0 faces turned outward"), std::string::npos)
      << mesh.output;
}

// Without a view, `paint` takes the three-quarter view (azimuth 30°, elevation 15°): the camera
// is the one asked for explicitly, and not the front view's.
TEST(Cli, PaintWithoutAViewPaintsTheThreeQuarterView) {
  TempDir dir;
  const auto camera_of = [&](const std::string& view, const std::string& name) {
    const auto project = dir.file(name);
    const CliRun r = cli("paint " + kBunny + " --size 256 --simplifier none " + view + " -o " +
                         project.string());
    EXPECT_EQ(r.status, 0) << r.output;
    return nlohmann::json::parse(read_text(project))["camera"];
  };
  const auto by_default = camera_of("", "default.suiboku");
  EXPECT_EQ(by_default["orbit"]["azimuth_deg"], 30.0);
  EXPECT_EQ(by_default["orbit"]["elevation_deg"], 15.0);
  EXPECT_EQ(by_default["world_to_camera"],
            camera_of("--azimuth 30 --elevation 15", "explicit.suiboku")["world_to_camera"]);
  EXPECT_NE(by_default["world_to_camera"],
            camera_of("--azimuth 0 --elevation 0", "front.suiboku")["world_to_camera"]);
}

// --timings names every stage once, in the pipeline's order, and its stages add up to the total
// (within the milliseconds lost to rounding each one down).
TEST(Cli, PaintTimingsNameEveryStageAndAddUp) {
  TempDir dir;
  const CliRun r =
      cli("paint " + kBunny + " --size 256 --timings -o " + dir.file("b.suiboku").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::size_t at = r.output.find("timings (ms):");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string line = r.output.substr(at, r.output.find('\n', at) - at);
  const std::vector<std::string> stages = {"loading the simplifier",
                                           "loading the mesh",
                                           "curvature",
                                           "lines",
                                           "simplifier",
                                           "silhouette",
                                           "vectorization",
                                           "painter's lines",
                                           "strokes and selection",
                                           "writing"};
  long sum = 0;
  std::size_t from = 0;
  for (const std::string& stage : stages) {
    const std::size_t p = line.find(" " + stage + " ", from);
    ASSERT_NE(p, std::string::npos) << stage << " missing or out of order in: " << line;
    from = p + stage.size() + 2;
    sum += std::stol(line.substr(from));
  }
  const std::size_t t = line.find("total ");
  ASSERT_NE(t, std::string::npos) << line;
  const long total = std::stol(line.substr(t + 6));
  EXPECT_GT(total, 0) << line;
  EXPECT_LE(sum, total) << line;
  EXPECT_GE(sum, total - static_cast<long>(stages.size()) - 2) << line;
  // Without the flag, nothing of it.
  const CliRun quiet = cli("paint " + kBunny + " --size 128 -o " + dir.file("q.suiboku").string());
  ASSERT_EQ(quiet.status, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("timings"), std::string::npos) << quiet.output;
}

TEST(Cli, InfoWarnsWhenTheMeshChanged) {
  TempDir dir;
  const auto mesh = dir.write(
      "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  const auto project = dir.file("t.suiboku");
  ASSERT_EQ(
      cli("paint " + mesh.string() + " --size 128 --simplifier none -o " + project.string()).status,
      0);
  dir.write("tri.obj", "v 0 0 0\nv 2 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  const CliRun r = cli("info " + project.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("has changed"), std::string::npos) << r.output;
}

// A tetrahedron stored inside out, then with one face wound the wrong way: `info` says how
// many faces loading turned, and the mesh is closed and outward either way.
TEST(Cli, InfoSaysHowManyFacesWereTurnedOutward) {
  TempDir dir;
  const std::string corners = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  for (const auto& [faces, turned] :
       {std::pair<std::string, std::string>{"f 1 2 3\nf 1 4 2\nf 2 4 3\nf 1 3 4\n", "4 faces"},
        std::pair<std::string, std::string>{"f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 3 4\n", "1 faces"}}) {
    const auto mesh = dir.write("tet.obj", corners + faces);
    const CliRun r = cli("info " + mesh.string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("oriented    " + turned + " turned outward"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("closed      yes (outward)"), std::string::npos) << r.output;
  }
}

TEST(Cli, PreviewPaintsTheProjectAsPngAndMillimetreSvg) {
  TempDir dir;
  const auto project = dir.file("bunny.suiboku"), png = dir.file("painting.png"),
             svg = dir.file("painting.svg");
  ASSERT_EQ(cli("paint " + kBunny + " --size 512 -o " + project.string()).status, 0);
  const CliRun r = cli("preview " + project.string() + " -o " + png.string() + " --dpi 100 --svg " +
                       svg.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  EXPECT_EQ(img.cols, 787);  // 200 mm at 100 dpi
  EXPECT_EQ(img.rows, 787);
  std::size_t picked = 0;
  const auto saved = nlohmann::json::parse(read_text(project));
  for (const auto& s : saved["strokes"]["items"]) picked += s["picked"].get<bool>();
  // The SVG parses as XML (by Python's parser, another route) and has one path per picked stroke.
  const CliRun parse = [&] {
    const std::string script =
        "import sys, xml.dom.minidom as m; d = m.parse(sys.argv[1]); s = d.documentElement; "
        "print(s.getAttribute('width'), s.getAttribute('height'), "
        "len([p for p in d.getElementsByTagName('path') if "
        "p.getAttribute('id').startswith('stroke-')]))";
    const std::string cmd = "/usr/bin/python3 -c \"" + script + "\" " + svg.string() + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    CliRun out{-1, ""};
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.output.append(buf.data(), n);
    out.status = WEXITSTATUS(::pclose(pipe));
    return out;
  }();
  ASSERT_EQ(parse.status, 0) << parse.output;
  EXPECT_EQ(parse.output, "200.000mm 200.000mm " + std::to_string(picked) + "\n");
  // Same project, same pixels.
  const auto again = dir.file("again.png");
  ASSERT_EQ(cli("preview " + project.string() + " -o " + again.string() + " --dpi 100").status, 0);
  EXPECT_EQ(read_text(again), read_text(png));
}

TEST(Cli, PlanWritesAProgramAndRefusesAnUnsafeOne) {
  TempDir dir;
  const auto project = dir.file("bunny.suiboku"), program = dir.file("program.json");
  ASSERT_EQ(cli("paint " + kBunny + " --size 512 -o " + project.string()).status, 0);
  const CliRun r = cli("plan " + project.string() + " -o " + program.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(read_text(program));
  EXPECT_EQ(j["suiboku_program"], 1);
  EXPECT_GT(j["summary"]["strokes"].get<int>(), 3);
  EXPECT_GT(j["summary"]["estimated_time_s"].get<double>(), 10.0);
  EXPECT_LE(j["summary"]["pen_up_travel_travel_order_mm"].get<double>(),
            j["summary"]["pen_up_travel_artist_order_mm"].get<double>());
  EXPECT_NE(r.output.find("estimated"), std::string::npos);
  // The naive plan (artist order, a dip before every stroke) is printed beside it, and this one
  // takes at most 0.7 of its time.
  const auto at = r.output.find("this plan takes ");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_LE(std::stod(r.output.substr(at + 16)), 0.7) << r.output;
  // A calibration with the paper out of reach: refused, nothing written.
  auto cal = nlohmann::json::parse(
      read_text(std::string(SUIBOKU_MODELS_DIR) + "/../resources/calibration.json"));
  cal["paper_rect"] = {330.0, 430.0, -60.0, 60.0};
  for (auto& p : cal["paper_probes"]) p[0] = p[0].get<double>() + 150.0;
  const auto bad = dir.write("far.json", cal.dump());
  const auto refused = dir.file("refused.json");
  const CliRun f = cli("plan " + project.string() + " --calibration " + bad.string() + " -o " +
                       refused.string());
  EXPECT_EQ(f.status, 1) << f.output;
  // Named by the calibration's field when it is read, before any motion.
  EXPECT_NE(f.output.find("far.json: paper_rect"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("out of the arm's reach"), std::string::npos) << f.output;
  EXPECT_FALSE(std::filesystem::exists(refused));
}

TEST(Cli, DrawsTheBunnyOnTheSimulatedDobotAsPlanned) {
  TempDir dir;
  const auto project = dir.file("bunny.suiboku"), program = dir.file("program.json"),
             trace = dir.file("trace.json");
  ASSERT_EQ(cli("paint " + kBunny + " --size 512 --simplifier none -o " + project.string()).status,
            0);
  const auto preview = dir.file("preview.png"), paper = dir.file("paper.png");
  ASSERT_EQ(cli("plan " + project.string() + " -o " + program.string() + " --preview " +
                preview.string() + " --dpi 150")
                .status,
            0);
  const auto planned = nlohmann::json::parse(read_text(program));
  // At 3 × real time: faster, a loaded host delivering late starves the look-ahead (the arm
  // brakes where the queue ran short), which is the host's time, not the plan's.
  suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM, {"--time-scale", "3", "--trace", trace.string(),
                                                    "--paper", paper.string(), "--dpi", "150"});
  ASSERT_FALSE(sim.port().empty());
  const CliRun r = cli("draw " + project.string() + " --port " + sim.port());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("drew "), std::string::npos) << r.output;
  ASSERT_EQ(sim.stop(), 0);
  // Every planned motion was executed once, in order, at the planned target; and the simulated
  // arm's time agrees with the planner's estimate.
  const auto executed = nlohmann::json::parse(read_text(trace))["commands"];
  std::vector<nlohmann::json> moves;
  for (const auto& c : executed) {
    EXPECT_EQ(c["alarm"], -1);
    // Moves and dwells; the connect sequence's WAIT 0 (which learns the next queue index) is
    // neither.
    const bool dwell = c["id"] == 110 && c["end_s"].get<double>() > c["start_s"].get<double>();
    if (c["moved"].get<bool>() || dwell) moves.push_back(c);
  }
  const auto& motions = planned["motions"];
  ASSERT_EQ(moves.size(), motions.size());
  for (std::size_t k = 0; k < moves.size(); ++k)
    for (int a = 0; a < 3; ++a)
      ASSERT_NEAR(moves[k]["to"][a].get<double>(), motions[k]["target"][a].get<double>(), 1e-3)
          << k;
  const double run =
      executed.back()["end_s"].get<double>() - executed.front()["start_s"].get<double>();
  // The arm's own time is the plan's; the gaps where its queue ran dry waiting for the client
  // are the host's (a loaded machine delivers late) and are not the plan's to estimate.
  double waiting = 0.0;
  for (std::size_t k = 1; k < executed.size(); ++k)
    waiting += std::max(
        0.0, executed[k]["start_s"].get<double>() - executed[k - 1]["end_s"].get<double>());
  // The plan cannot know where the arm starts: its first move (home) is estimated as 0 s, and the
  // arm's time for it is left out (1.2 s of the 123 s here).
  ASSERT_EQ(motions[0]["action"], "home");
  EXPECT_EQ(motions[0]["duration_s"].get<double>(), 0.0);
  const double to_home = moves[0]["end_s"].get<double>() - moves[0]["start_s"].get<double>();
  const double estimate = planned["summary"]["estimated_time_s"].get<double>();
  std::cout << "simulated drawing " << run << " s, of which " << waiting
            << " s waiting for commands and " << to_home << " s to home; estimated " << estimate
            << " s\n";
  EXPECT_NEAR(run - waiting - to_home, estimate, 0.05 * estimate);
  EXPECT_LT(run, 2.0 * estimate);
  // The paper the simulated arm painted matches the digital preview on the same sheet at the same
  // dpi: ink masks (darker than 85 % of the paper's median) overlap with IoU ≥ 0.85.
  const cv::Mat sim_paper = cv::imread(paper.string(), cv::IMREAD_GRAYSCALE),
                digital = cv::imread(preview.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(sim_paper.empty());
  ASSERT_EQ(sim_paper.size(), digital.size());
  std::vector<std::uint8_t> values(digital.begin<std::uint8_t>(), digital.end<std::uint8_t>());
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  const double threshold = 0.85 * values[values.size() / 2];
  const cv::Mat a = sim_paper < threshold, b = digital < threshold;
  const double inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  ASSERT_GT(uni, 1000.0);
  std::cout << "simulated paper vs digital preview: ink IoU " << inter / uni << "\n";
  EXPECT_GE(inter / uni, 0.85);
  // An unsafe program (the paper out of reach) is refused before the port is opened: the arm
  // executes nothing.
  auto cal = nlohmann::json::parse(
      read_text(std::string(SUIBOKU_MODELS_DIR) + "/../resources/calibration.json"));
  cal["paper_rect"] = {330.0, 430.0, -60.0, 60.0};
  for (auto& p : cal["paper_probes"]) p[0] = p[0].get<double>() + 150.0;
  const auto far = dir.write("far.json", cal.dump());
  const auto trace2 = dir.file("trace2.json");
  suiboku::test::SimProcess sim2(SUIBOKU_DOBOT_SIM, {"--trace", trace2.string()});
  const CliRun refused =
      cli("draw " + project.string() + " --calibration " + far.string() + " --port " + sim2.port());
  EXPECT_EQ(refused.status, 1) << refused.output;
  // Refused when the calibration is read, naming its field, before any byte reaches the port.
  EXPECT_NE(refused.output.find("far.json: paper_rect"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("out of the arm's reach"), std::string::npos) << refused.output;
  ASSERT_EQ(sim2.stop(), 0);
  EXPECT_TRUE(nlohmann::json::parse(read_text(trace2))["commands"].empty());
}

// The CP targets dobot-sim executed, in order, as it wrote them.
std::vector<std::string> executed_draws(const std::filesystem::path& trace) {
  const auto doc = nlohmann::json::parse(read_text(trace));  // kept: the loop refers into it
  std::vector<std::string> out;
  for (const auto& c : doc["commands"])
    if (c["id"] == 91 && c["moved"].get<bool>()) out.push_back(c["to"].dump());
  return out;
}

TEST(Cli, FaultsAndAResumeNeitherLoseNorRepeatADrawingMove) {
  TempDir dir;
  const auto project = dir.file("bunny.suiboku");
  ASSERT_EQ(cli("paint " + kBunny + " --size 512 --simplifier none -o " + project.string()).status,
            0);
  // The fault-free run.
  const auto clean_trace = dir.file("clean.json");
  {
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                                  {"--time-scale", "20", "--trace", clean_trace.string()});
    const CliRun r = cli("draw " + project.string() + " --port " + sim.port() + " --journal " +
                         dir.file("clean.journal").string());
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_EQ(sim.stop(), 0);
  }
  // 1 % of the bytes corrupted both ways, replies delayed 0–25 ms (some after the client's 20 ms
  // timeout), and the cable pulled once: the first draw fails, --resume finishes it.
  const auto trace = dir.file("faulty.json"), journal = dir.file("faulty.journal"),
             link = dir.file("port");
  suiboku::test::SimProcess sim(
      SUIBOKU_DOBOT_SIM,
      {"--time-scale", "20", "--trace", trace.string(), "--link", link.string(), "--corrupt-rate",
       "0.01", "--reply-delay", "0:25", "--disconnect-after", "150", "--seed", "3"});
  const std::string draw = "draw " + project.string() + " --port " + link.string() + " --journal " +
                           journal.string() + " --reply-timeout-ms 20";
  const CliRun first = cli(draw);
  EXPECT_EQ(first.status, 1) << first.output;
  EXPECT_NE(first.output.find("the port went away"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("--resume"), std::string::npos) << first.output;
  const CliRun resumed = cli(draw + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming after"), std::string::npos) << resumed.output;
  std::cout << resumed.output.substr(resumed.output.rfind("drew ")) << "\n";
  ASSERT_EQ(sim.stop(), 0);
  EXPECT_TRUE(nlohmann::json::parse(read_text(journal))["complete"].get<bool>());
  const auto clean = executed_draws(clean_trace), faulty = executed_draws(trace);
  ASSERT_GT(clean.size(), 100u);
  EXPECT_EQ(faulty, clean);  // exactly: no stroke lost, none drawn twice
  // Once complete, --resume has nothing left to do.
  suiboku::test::SimProcess idle(SUIBOKU_DOBOT_SIM, {});
  const CliRun again = cli("draw " + project.string() + " --port " + idle.port() + " --journal " +
                           journal.string() + " --resume");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("already complete"), std::string::npos) << again.output;
}

TEST(Cli, AnInjectedAlarmStopsTheDrawingByNameAndResumeFinishesIt) {
  TempDir dir;
  const auto project = dir.file("bunny.suiboku"), program = dir.file("program.json"),
             trace = dir.file("trace.json"), journal = dir.file("journal");
  ASSERT_EQ(cli("paint " + kBunny + " --size 512 --simplifier none -o " + project.string()).status,
            0);
  ASSERT_EQ(cli("plan " + project.string() + " -o " + program.string()).status, 0);
  suiboku::test::SimProcess sim(
      SUIBOKU_DOBOT_SIM, {"--time-scale", "20", "--trace", trace.string(), "--alarm-after", "120",
                          "--alarm-code", "0x50"});
  // The program file, drawn after homing: a lost step on joint 1 latches mid-drawing.
  const std::string draw = "draw " + program.string() + " --port " + sim.port() + " --journal " +
                           journal.string() + " --home";
  const CliRun first = cli(draw);
  EXPECT_EQ(first.status, 1) << first.output;
  EXPECT_NE(first.output.find("lose step: axis 1"), std::string::npos) << first.output;
  const CliRun resumed = cli(draw + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("lose step: axis 1 latched; clearing it"), std::string::npos)
      << resumed.output;
  ASSERT_EQ(sim.stop(), 0);
  // Every planned CP target drawn once, in order (float32 on the wire).
  const auto planned = nlohmann::json::parse(read_text(program));
  std::vector<std::array<double, 3>> want;
  for (const auto& m : planned["motions"])
    if (m["kind"] == "draw")
      want.push_back({m["target"][0].get<double>(), m["target"][1].get<double>(),
                      m["target"][2].get<double>()});
  const auto got = executed_draws(trace);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto xyz = nlohmann::json::parse(got[i]);
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(xyz[a].get<double>(), want[i][a], 1e-3) << i;
  }
}

namespace {

// A small program for the link tests: the bunny at 256² (36 strokes, 338 CP moves), or its first
// `strokes` strokes (every motion up to the last of that stroke).
std::filesystem::path small_program(const TempDir& dir, int strokes = 0) {
  const auto project = dir.file("small.suiboku"), program = dir.file("small.json");
  EXPECT_EQ(cli("paint " + kBunny + " --size 256 --simplifier none -o " + project.string()).status,
            0);
  EXPECT_EQ(cli("plan " + project.string() + " -o " + program.string()).status, 0);
  if (!strokes) return program;
  auto doc = nlohmann::json::parse(read_text(program));
  std::set<std::uint64_t> seen;
  std::size_t end = 0;
  for (std::size_t k = 0; k < doc["motions"].size(); ++k) {
    const std::uint64_t id = doc["motions"][k].value("stroke", std::uint64_t{0});
    if (!id) continue;
    seen.insert(id);
    if (seen.size() <= static_cast<std::size_t>(strokes)) end = k;
  }
  doc["motions"].erase(doc["motions"].begin() + static_cast<long>(end) + 1, doc["motions"].end());
  return dir.write("first_strokes.json", doc.dump());
}

// Draws `program` on `port`, again after every failure (at most 12 times) — with --resume once the
// journal exists, as the errors say; the number of retries, or -1 when it never finished.
int draw_resuming(const std::filesystem::path& program, const std::string& port,
                  const std::filesystem::path& journal, std::string* last_output) {
  const std::string draw = "draw " + program.string() + " --port " + port + " --journal " +
                           journal.string() + " --reply-timeout-ms 80";
  for (int resumes = 0; resumes <= 12; ++resumes) {
    const CliRun r = cli(draw + (std::filesystem::exists(journal) ? " --resume" : ""));
    *last_output = r.output;
    if (r.status == 0) return resumes;
    EXPECT_EQ(r.status, 1) << r.output;
    if (resumes) {
      EXPECT_EQ(r.output.find("already complete"), std::string::npos) << r.output;
    }
  }
  return -1;
}

}  // namespace

// The done-when of the link: byte drops, bit flips (two adjacent ones too) and held-back replies
// from an independent man-in-the-middle at 1 %, --resume after every failure; and dobot-sim's own
// byte drops. Every run's executed CP targets equal the fault-free run's.
TEST(CliLink, DropsFlipsAndDelaysAt1PercentLoseRepeatAndCorruptNothing) {
  TempDir dir;
  const auto program = small_program(dir, 2);
  const auto clean_trace = dir.file("clean.json");
  {
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                                  {"--time-scale", "50", "--trace", clean_trace.string()});
    std::string out;
    ASSERT_EQ(draw_resuming(program, sim.port(), dir.file("clean.journal"), &out), 0) << out;
    ASSERT_EQ(sim.stop(), 0);
  }
  const auto clean = executed_draws(clean_trace);
  ASSERT_GT(clean.size(), 20u);
  std::vector<int> resumes;
  for (const int seed : {1, 2, 3, 0}) {
    const auto trace = dir.file("trace" + std::to_string(seed) + ".json");
    std::vector<std::string> sim_args{"--time-scale", "50", "--trace", trace.string()};
    if (seed == 0)  // dobot-sim's own faults: bytes dropped both ways
      sim_args.insert(sim_args.end(), {"--drop-rate", "0.01", "--seed", "7"});
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM, sim_args);
    std::optional<suiboku::test::SimProcess> mitm;
    if (seed)
      mitm.emplace(SUIBOKU_DOBOT_MITM,
                   std::vector<std::string>{"--device", sim.port(), "--drop-rate", "0.01",
                                            "--flip-rate", "0.01", "--seed", std::to_string(seed)});
    std::string out;
    const int n = draw_resuming(program, mitm ? mitm->port() : sim.port(),
                                dir.file("j" + std::to_string(seed)), &out);
    if (mitm) {
      EXPECT_EQ(mitm->stop(), 0);
    }
    ASSERT_EQ(sim.stop(), 0);
    ASSERT_GE(n, 0) << "seed " << seed << ": " << out;
    std::cout << "seed " << seed << ": " << n << " resumes; " << out.substr(out.rfind("link: "))
              << "\n";
    EXPECT_EQ(executed_draws(trace), clean) << "seed " << seed;  // none lost, twice or corrupted
    if (seed) resumes.push_back(n);
  }
  std::sort(resumes.begin(), resumes.end());
  EXPECT_LE(resumes[resumes.size() / 2], 3);
}

namespace {

// Runs the CLI, sends SIGINT once `cue` appears in its output, and returns its status and output.
CliRun interrupt_when(const std::string& args, const std::string& cue) {
  int out[2];
  if (pipe(out) != 0) return {-1, "pipe"};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    dup2(out[1], STDERR_FILENO);
    close(out[0]);
    execl("/bin/sh", "sh", "-c", (std::string("exec ") + SUIBOKU_CLI + " " + args).c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  CliRun r{-1, ""};
  bool sent = false;
  char buf[512];
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) > 0;) {
    r.output.append(buf, static_cast<std::size_t>(n));
    if (!sent && r.output.find(cue) != std::string::npos) sent = kill(pid, SIGINT) == 0;
  }
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The program with its first dwell made `seconds` long (a dip the arm is still in).
std::filesystem::path with_long_dwell(const TempDir& dir, const std::filesystem::path& program,
                                      double seconds) {
  auto doc = nlohmann::json::parse(read_text(program));
  for (auto& m : doc["motions"])
    if (m["kind"] == "dwell") {
      m["duration_s"] = seconds;
      break;
    }
  return dir.write("long_dwell.json", doc.dump());
}

}  // namespace

TEST(CliLink, CtrlCDuringTheResumeWaitStopsCleanlyWithExit3) {
  TempDir dir;
  const auto program = with_long_dwell(dir, small_program(dir, 3), 30.0);
  const auto journal = dir.file("journal"), link = dir.file("port");
  // The cable is pulled while the arm dwells 30 s with commands queued behind the dwell.
  suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                                {"--link", link.string(), "--disconnect-after", "12"});
  const std::string draw =
      "draw " + program.string() + " --port " + link.string() + " --journal " + journal.string();
  const CliRun first = cli(draw);
  ASSERT_EQ(first.status, 1) << first.output;
  EXPECT_NE(first.output.find("the connection was lost: run the same command with --resume"),
            std::string::npos)
      << first.output;
  const auto start = std::chrono::steady_clock::now();
  const CliRun r = interrupt_when(draw + " --resume", "waiting for the Dobot to finish");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("paused after 0 of"), std::string::npos) << r.output;
  EXPECT_LT(s, 28.0);  // did not sit out the 30 s dwell (a bound a loaded machine keeps)
  // The journal is intact: a later resume continues.
  EXPECT_FALSE(nlohmann::json::parse(read_text(journal))["complete"].get<bool>());
  ASSERT_EQ(sim.stop(), 0);
}

TEST(CliLink, AfterAPowerCycleResumeRedrawsExactlyTheUnprovenStrokes) {
  TempDir dir;
  const auto program = small_program(dir);
  const auto journal = dir.file("journal"), trace1 = dir.file("t1.json"),
             trace2 = dir.file("t2.json");
  const std::string draw = "draw " + program.string() + " --journal " + journal.string();
  const std::size_t motions = nlohmann::json::parse(read_text(program))["motions"].size();
  {
    // Drawing until the cable is pulled two thirds of the way; then the arm is switched off.
    suiboku::test::SimProcess sim(
        SUIBOKU_DOBOT_SIM, {"--time-scale", "50", "--trace", trace1.string(), "--disconnect-after",
                            std::to_string(2 * motions / 3)});
    const CliRun first = cli(draw + " --port " + sim.port());
    ASSERT_EQ(first.status, 1) << first.output;
    ASSERT_EQ(sim.stop(), 0);
  }
  const auto j = nlohmann::json::parse(read_text(journal));
  const std::size_t proven = j["done_motions"].get<std::size_t>();
  ASSERT_FALSE(j["complete"].get<bool>());
  const auto planned = nlohmann::json::parse(read_text(program))["motions"];
  std::vector<std::string> before, after;
  for (std::size_t k = 0; k < planned.size(); ++k)
    if (planned[k]["kind"] == "draw") {
      auto t = planned[k]["target"];
      const std::string xyz = nlohmann::json::array({static_cast<float>(t[0].get<double>()),
                                                     static_cast<float>(t[1].get<double>()),
                                                     static_cast<float>(t[2].get<double>())})
                                  .dump();
      (k < proven ? before : after).push_back(xyz);
    }
  // The journal claims no more than the first arm drew.
  const auto drawn1 = executed_draws(trace1);
  ASSERT_GE(drawn1.size(), before.size());
  EXPECT_GT(before.size(), 0u);
  // A freshly powered arm (index 0, clock 0): the resume does not claim completion and draws
  // exactly the strokes the journal cannot prove.
  suiboku::test::SimProcess fresh(SUIBOKU_DOBOT_SIM,
                                  {"--time-scale", "50", "--trace", trace2.string()});
  const CliRun resumed = cli(draw + " --port " + fresh.port() + " --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(resumed.output.find("already complete"), std::string::npos) << resumed.output;
  EXPECT_NE(resumed.output.find("per the journal: the Dobot restarted since"), std::string::npos)
      << resumed.output;
  ASSERT_EQ(fresh.stop(), 0);
  const auto drawn2 = executed_draws(trace2);
  ASSERT_EQ(drawn2.size(), after.size());
  for (std::size_t i = 0; i < after.size(); ++i)
    EXPECT_EQ(nlohmann::json::parse(drawn2[i]), nlohmann::json::parse(after[i])) << i;
}

TEST(CliErrors, BadInputIsAClearErrorAndWritesNothing) {
  TempDir dir;
  const std::string out = dir.file("out.png").string();
  const std::string garbage = dir.write("garbage.obj", "this is not a mesh\n\x01\x02\x03").string();
  const std::string nan_mesh =
      dir.write("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n").string();
  const std::string bad_cam =
      dir.write("cam.json", R"({"suiboku_camera": 1, "orbit": {"azimuth_deg": "x"}})").string();
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"", 2, "no command"},
      {"paint-everything", 2, "unknown command"},
      {"lines -o " + out, 2, "exactly one MESH"},
      {"lines " + kBunny, 2, "-o is required"},
      {"lines " + kBunny + " --azimuth abc -o " + out, 2, "--azimuth: expected a number"},
      {"lines " + kBunny + " --elevation 100 -o " + out, 2, "--elevation: 100 is out of range"},
      {"lines " + kBunny + " --size 10x10 -o " + out, 2, "--size"},
      {"lines " + kBunny + " --size 12ax3 -o " + out, 2, "--size"},
      {"lines " + kBunny + " --types oc,ridges -o " + out, 2, "unknown line type 'ridges'"},
      {"lines " + kBunny + " --wobble -o " + out, 2, "unknown option --wobble"},
      {"lines " + kBunny + " --camera " + bad_cam + " --azimuth 3 -o " + out, 2,
       "cannot be combined"},
      {"lines " + dir.file("missing.ply").string() + " -o " + out, 1, "missing.ply: no such file"},
      {"lines " + garbage + " -o " + out, 1, "garbage.obj"},
      {"lines " + nan_mesh + " -o " + out, 1, "not a finite number"},
      {"lines " + kBunny + " --camera " + bad_cam + " -o " + out, 1, "orbit.azimuth_deg"},
      {"lines " + kBunny + " --camera " + dir.file("nocam.json").string() + " -o " + out, 1,
       "nocam.json"},
      {"lines " + kBunny + " -o " + dir.file("no/such/dir/x.png").string(), 1, "does not exist"},
      {"render " + garbage + " -o " + out, 1, "garbage.obj"},
      {"simplify " + garbage + " -o " + out, 1, "garbage.obj: not an image"},
      {"simplify " + kBunny + " -o " + out, 1, "not an image"},
      {"simplify " + std::string(SUIBOKU_MODELS_DIR) +
           "/simplifier_reference/96x128_input.png --model " + dir.file("none.onnx").string() +
           " -o " + out,
       1, "none.onnx: no such file"},
      {"simplify " + std::string(SUIBOKU_MODELS_DIR) +
           "/simplifier_reference/96x128_input.png --model " + garbage + " -o " + out,
       1, "garbage.obj: not an ONNX model"},
      {"simplify x.png --threshold 2 -o " + out, 2, "--threshold"},
      {"training-pairs " + kBunny + " --views 0 -o " + dir.path().string(), 2,
       "--views: 0 is out of range"},
      {"training-pairs " + kBunny + " -o " + dir.file("nodir").string(), 1,
       "nodir: output directory does not exist"},
      {"training-pairs " + garbage + " -o " + dir.path().string(), 1, "garbage.obj"},
      {"vectorize -o " + out, 2, "exactly one input image"},
      {"vectorize " + garbage + " -o " + out, 1, "garbage.obj: not an image"},
      {"vectorize x.png --mu 0 -o " + out, 2, "--mu"},
      {"paint " + kBunny + " --pick some -o " + out, 2, "--pick: 'some'"},
      {"paint " + kBunny + " --simplifier fast -o " + out, 2, "--simplifier: 'fast'"},
      {"paint " + kBunny + " --simplifier none --model m.onnx -o " + out, 2,
       "need --simplifier neural"},
      {"paint " + kBunny + " --model " + dir.file("none.onnx").string() + " -o " + out, 1,
       "none.onnx: no such file"},
      {"paint " + garbage + " -o " + out, 1, "garbage.obj"},
      {"info", 2, "exactly one FILE"},
      {"info " + garbage, 1, "garbage.obj"},
      {"preview -o " + out, 2, "exactly one PROJECT"},
      {"preview " + dir.file("none.suiboku").string() + " -o " + out, 1,
       "none.suiboku: no such file"},
      {"preview " + garbage + " -o " + out, 1, "garbage.obj: not valid JSON"},
      {"preview x.suiboku --dpi 0 -o " + out, 2, "--dpi"},
      {"style-sheet -o " + dir.file("nodir").string(), 1, "output directory does not exist"},
      {"plan x.suiboku --order fastest -o " + out, 2, "--order: 'fastest'"},
      {"draw x.suiboku", 2, "--port is required"},
      {"ports extra", 2, "ports takes no arguments"},
      {"draw " + dir.file("none.suiboku").string() + " --port /dev/null", 1,
       "none.suiboku: no such file"},
      {"plan " + garbage + " -o " + out, 1, "garbage.obj"},
      {"plan x.suiboku --calibration " + garbage + " -o " + out, 1, "garbage.obj: not valid JSON"},
      {"info " + dir.write("bad.suiboku", "{\"suiboku_project\": 7}").string(), 1,
       "suiboku_project: version 7 is newer"},
      {"draw " + dir.write("newer.json", "{\"suiboku_program\": 2}").string() + " --port /dev/null",
       1, "newer.json: suiboku_program: version 2 is newer"},
      {"draw " +
           dir.write("badmotion.json",
                     R"({"suiboku_program": 1, "summary": {"strokes": 0, "dips": 0,)"
                     R"( "drawn_mm": 0, "travel_mm": 0, "pen_up_travel_artist_order_mm": 0,)"
                     R"( "pen_up_travel_travel_order_mm": 0, "estimated_time_s": 0,)"
                     R"( "scale_mm_per_px": 1}, "image_map": {"scale_mm_per_px": 1,)"
                     R"( "centroid_px": [0, 0], "origin_mm": [0, 0]}, "motions": [{"kind":)"
                     R"( "travel", "target": [400, 0, 30], "speed_mm_s": 100, "duration_s": 1,)"
                     R"( "stroke": 0, "action": "A_tran"}]})")
               .string() +
           " --port /dev/null",
       1, "badmotion.json: motion 0 (travel) at (400, 0, 30): unreachable"},
      {"draw " + dir.write("ok.suiboku.json", "{\"suiboku_program\": 1}").string() +
           " --port /dev/null",
       1, "ok.suiboku.json: summary: missing"},
  };
  for (const Case& c : cases) {
    const CliRun r = cli(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
  // No temporary files were left behind either.
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().rfind(".out.png", 0), std::string::npos) << e.path();
}

namespace {

// A project painted from a small sphere, as JSON to be made hostile, and its file.
nlohmann::json sphere_project(const TempDir& dir, std::filesystem::path& file) {
  const auto mesh = dir.write(
      "sphere.off", suiboku::test::mesh_file_text(suiboku::test::make_icosphere(2, 1.0f), "off"));
  file = dir.file("sphere.suiboku");
  const CliRun r = cli("paint " + mesh.string() + " --simplifier none --pick all --size 256 -o " +
                       file.string());
  EXPECT_EQ(r.status, 0) << r.output;
  return nlohmann::json::parse(read_text(file));
}

// `j` dumped with the string "@@" replaced by `raw` (a number nlohmann would not write).
std::string with_raw(const nlohmann::json& j, const std::string& raw) {
  std::string text = j.dump(1);
  const std::size_t at = text.find("\"@@\"");
  EXPECT_NE(at, std::string::npos);
  return text.replace(at, 4, raw);
}

}  // namespace

// The hostile inputs, each a clear error naming the file and the field (or what is wrong),
// exit status 1, and no output written; outputs that are inputs are refused and left intact.
TEST(CliErrors, HostileMeshesProjectsAndOutputsAreRefusedByName) {
  TempDir dir;
  const std::string out = dir.file("out.png").string();
  const std::string sphere_off =
      suiboku::test::mesh_file_text(suiboku::test::make_icosphere(2, 1.0f), "off");
  const std::string sphere_ply =
      suiboku::test::mesh_file_text(suiboku::test::make_icosphere(2, 1.0f), "ply-binary");
  const auto mesh = [&](const std::string& name, const std::string& text) {
    return dir.write(name, text).string();
  };
  const std::string fifo = dir.file("fifo.ply").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);

  std::filesystem::path project_file;
  const nlohmann::json project = sphere_project(dir, project_file);
  const std::string p = project_file.string();
  ASSERT_GT(project["strokes"]["items"].size(), 0u);
  const auto variant = [&](const std::string& name, const auto& edit) {
    nlohmann::json j = project;
    edit(j);
    return dir.write(name, j.dump(1)).string();
  };
  nlohmann::json overflow = project;
  overflow["painting"]["paper"]["width_mm"] = "@@";
  const std::string overflowing =
      dir.write("overflow.suiboku", with_raw(overflow, "1e999")).string();
  const std::string one_point = variant("one_point.suiboku", [](nlohmann::json& j) {
    auto& pts = j["strokes"]["items"][0]["points"];
    pts.erase(pts.begin() + 1, pts.end());
  });
  const std::string stray = variant("stray.suiboku", [](nlohmann::json& j) {
    j["strokes"]["items"][0]["points"][0] = {5000.0, 100.0};
  });
  const std::string huge = variant("huge.suiboku", [](nlohmann::json& j) {
    j["strokes"]["items"][0]["points"][0] = {1e308, 2147483648.0};
  });

  const nlohmann::json calibration = nlohmann::json::parse(
      read_text(std::string(SUIBOKU_MODELS_DIR) + "/../resources/calibration.json"));
  nlohmann::json cal_overflow = calibration;
  cal_overflow["safe_height_mm"] = "@@";
  const std::string cal_big = dir.write("big.json", with_raw(cal_overflow, "1e999")).string();
  nlohmann::json flat = calibration;
  flat["descent_table"][2] = flat["descent_table"][1];
  const std::string cal_flat = dir.write("flat.json", flat.dump()).string();
  nlohmann::json far = calibration;
  far["light_ink"]["centre"] = {600.0, 0.0};
  const std::string cal_far = dir.write("far.json", far.dump()).string();

  const std::string motion =
      R"({"kind": "travel", "target": [200, 0, 30], "speed_mm_s": 100, "duration_s": 1,)"
      R"( "stroke": 0, "action": "A_fly"})";
  const std::string summary =
      R"("summary": {"strokes": 0, "dips": 0, "drawn_mm": 0, "travel_mm": 0,)"
      R"( "pen_up_travel_artist_order_mm": 0, "pen_up_travel_travel_order_mm": 0,)"
      R"( "estimated_time_s": 0, "scale_mm_per_px": 1}, "image_map": {"scale_mm_per_px": 1,)"
      R"( "centroid_px": [0, 0], "origin_mm": [0, 0]})";
  const std::string fly = dir.write("fly.json", "{\"suiboku_program\": 1, " + summary +
                                                    ", \"motions\": [" + motion + "]}")
                              .string();
  const std::string unversioned =
      dir.write("unversioned.json", "{" + summary + ", \"motions\": [" + motion + "]}").string();
  const std::string bad_models = std::string(SUIBOKU_TEST_DATA_DIR) + "/onnx/";
  const std::string drawing =
      std::string(SUIBOKU_MODELS_DIR) + "/simplifier_reference/96x128_input.png";

  struct Case {
    std::string args, named, what;
  };
  const std::vector<Case> cases = {
      {"lines " +
           mesh("cut.off", sphere_off.substr(0, sphere_off.rfind('\n', sphere_off.size() / 2))),
       "cut.off", "ends after"},
      {"lines " + mesh("cut.ply", sphere_ply.substr(0, sphere_ply.size() / 2)), "cut.ply",
       "truncated"},
      {"info " + mesh("many.off", "OFF\n10000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "many.off",
       "10000000 vertices"},
      {"lines " + mesh("spin.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), "spin.ply",
       "end_header"},
      {"lines " + fifo, "fifo.ply", "FIFO"},
      {"lines " + mesh("beyond.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), "beyond.off",
       "refers to vertex 7, outside [0, 3)"},
      {"lines " + mesh("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
       "negative.off", "refers to vertex -1"},
      {"lines " + mesh("far.off", "OFF\n3 1 0\n0 0 0\n1e38 0 0\n0 1 0\n3 0 1 2\n"), "far.off",
       "beyond"},
      {"lines " + dir.file("sphere.off").string() + " --svg " + dir.file("nodir/x.svg").string(),
       "nodir/x.svg", "does not exist"},
      {"preview " + p + " --svg " + dir.file("nodir/x.svg").string(), "nodir/x.svg",
       "does not exist"},
      {"preview " + overflowing, "overflow.suiboku: painting.paper.width_mm", "number overflow"},
      {"plan " + one_point, "one_point.suiboku: strokes.items[0] (stroke", "at least 2 points"},
      {"preview " + stray, "stray.suiboku: strokes.items[0]", "outside the 256x256 image"},
      {"preview " + huge, "huge.suiboku: strokes.items[0]", "outside the 256x256 image"},
      {"plan " + p + " --calibration " + cal_big, "big.json: safe_height_mm", "number overflow"},
      {"plan " + p + " --calibration " + cal_flat, "flat.json: descent_table[2]", "increase"},
      {"plan " + p + " --calibration " + cal_far, "far.json: light_ink.centre", "out of the arm"},
      {"draw " + fly + " --port /dev/null", "fly.json: motions[0].action",
       "unknown action 'A_fly'"},
      {"draw " + unversioned + " --port /dev/null", "unversioned.json: suiboku_program", "missing"},
      {"simplify " + drawing + " --model " + bad_models + "three_channels_in.onnx",
       "three_channels_in.onnx", "cannot run on a 1-channel"},
      {"simplify " + drawing + " --model " + bad_models + "half_size.onnx", "half_size.onnx",
       "output is 1x1x8x8"},
      {"simplify " + drawing + " --model " + bad_models + "two_channels.onnx", "two_channels.onnx",
       "1x2x16x16"},
      {"simplify " + drawing + " --model " + bad_models + "not_finite.onnx", "not_finite.onnx",
       "not finite"},
  };
  for (const Case& c : cases) {
    const CliRun r =
        cli(c.args +
            (c.args.rfind("info", 0) == 0 || c.args.rfind("draw", 0) == 0 ? "" : " -o " + out));
    EXPECT_EQ(r.status, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.named), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.what), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("json.exception"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }

  // An output that is an input (by inode, here through a second name) is refused, input intact.
  std::filesystem::create_hard_link(p, dir.file("same.suiboku"));
  const std::string same = dir.file("same.suiboku").string();
  const std::string project_text = read_text(p), mesh_text = read_text(dir.file("sphere.off"));
  const std::string m = dir.file("sphere.off").string();
  for (const std::string& args :
       {"lines " + m + " -o " + m, "paint " + m + " --simplifier none -o " + m,
        "preview " + p + " -o " + same, "plan " + p + " -o " + p}) {
    const CliRun r = cli(args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("refusing to write: is the input file"), std::string::npos)
        << args << "\n"
        << r.output;
  }
  EXPECT_EQ(read_text(p), project_text);
  EXPECT_EQ(read_text(dir.file("sphere.off")), mesh_text);
}

// The planner's size: one straight 8 px stroke keeps the image's own scale (it once filled the
// sheet: 35 dips, 12.6 m of travel, 23 GB), and a zigzag far longer than any painting is refused
// by stroke before a single robot sample is made.
TEST(CliErrors, AnEightPixelLinePlansSmallAndAnEndlessZigzagIsRefusedByStroke) {
  TempDir dir;
  std::filesystem::path project_file;
  const nlohmann::json project = sphere_project(dir, project_file);
  ASSERT_EQ(cli("plan " + project_file.string() + " -o " + dir.file("full.json").string()).status,
            0);
  const double image_scale =
      nlohmann::json::parse(read_text(dir.file("full.json")))["summary"]["scale_mm_per_px"]
          .get<double>();
  const auto only_stroke = [&](const std::string& name, const nlohmann::json& points) {
    nlohmann::json j = project;
    auto& items = j["strokes"]["items"];
    items.erase(items.begin() + 1, items.end());
    items[0]["points"] = points;
    items[0]["picked"] = true;
    return dir.write(name, j.dump(1)).string();
  };

  const std::string line = only_stroke("line.suiboku", {{124.0, 128.0}, {132.0, 128.0}});
  const std::string program = dir.file("line.json").string();
  const CliRun r = cli("plan " + line + " -o " + program);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json plan = nlohmann::json::parse(read_text(program));
  EXPECT_NEAR(plan["summary"]["scale_mm_per_px"].get<double>(), image_scale, 1e-6 * image_scale);
  EXPECT_LT(plan["summary"]["drawn_mm"].get<double>(), 8.5 * image_scale);
  EXPECT_LE(plan["summary"]["dips"].get<int>(), 2);
  EXPECT_LT(plan["motions"].size(), 200u);

  nlohmann::json zigzag = nlohmann::json::array();
  for (int i = 0; i < 200; ++i)  // one control point per point: the fit follows every zig
    zigzag.push_back({i % 2 ? 250.0 : 6.0, 6.0 + 244.0 * i / 199.0});
  const std::string endless = only_stroke("zigzag.suiboku", zigzag);
  const std::string refused = dir.file("zigzag.json").string();
  const CliRun z = cli("plan " + endless + " -o " + refused);
  EXPECT_EQ(z.status, 1) << z.output;
  EXPECT_NE(z.output.find("zigzag.suiboku"), std::string::npos) << z.output;
  EXPECT_NE(z.output.find("mm long on the sheet"), std::string::npos) << z.output;
  EXPECT_FALSE(std::filesystem::exists(refused));
}
