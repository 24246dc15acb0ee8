// suiboku-cli paint MESH [camera options] [--mu 160] [--pick auto|outside|all|none] [--detail X]
//   [--simplifier neural|none] [--model PATH] [--threshold T] -o PROJECT.suiboku
//   [--rough OUT.png] [--simplified OUT.png] [--preview OUT.png] [--timings]
// The headless Extract: core's extract() (core/pipeline/extraction.hpp, the GUI's Extract too)
// from the flags, saved as a project (core/pipeline/project.hpp). The default pick is auto: the
// strokes a painter keeps at --detail, 0 the outline … 1 rich (core/strokes/stroke_selection.hpp).
// --timings prints where the run's wall time went, stage by stage, on stderr.
#include <chrono>
#include <iostream>
#include <sstream>

#include "app/cli/camera_options.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "core/io/data_files.hpp"
#include "core/io/image_io.hpp"
#include "core/pipeline/extraction.hpp"
#include "core/vectorize/polylines_io.hpp"

namespace suiboku::cli {
namespace {

PaintOptions paint_options_from_arguments(const Arguments& args) {
  PaintOptions options;
  options.vectorize.mu = static_cast<float>(args.number(kMuOption).value_or(options.vectorize.mu));
  if (const auto pick = args.choice(kPickOption)) options.pick = *parse_default_pick(*pick);
  if (const auto d = args.number(kDetailOption)) {
    if (options.pick != DefaultPick::Auto) throw UsageError("--detail needs --pick auto");
    options.selection.detail = static_cast<float>(*d);
  }
  if (const auto mode = args.choice(kSimplifierOption))
    options.simplifier = *parse_simplifier_mode(*mode);
  if (options.simplifier == SimplifierMode::None &&
      (args.has(kModelOption) || args.has(kSimplifierThresholdOption)))
    throw UsageError("--model and --threshold need --simplifier neural");
  if (const auto t = args.number(kSimplifierThresholdOption))
    options.simplifier_threshold = static_cast<float>(*t);
  return options;
}

cv::Mat picks_preview(const Project& project) {
  std::vector<bool> faded;
  std::vector<Polyline2D> shapes;
  for (const Stroke& s : project.strokes.strokes) {
    shapes.push_back(s.shape);
    faded.push_back(!s.picked);
  }
  return draw_polylines_coloured(shapes, project.camera.width, project.camera.height, &faded);
}

// Wall time per stage, from the extraction's progress hooks: each stage lasts until the next one
// starts; what runs before the first hook is the simplifier's loading.
class StageClock {
 public:
  StageClock() : start_(Clock::now()), last_(start_) {}
  void next(const std::string& stage) {
    const Clock::time_point now = Clock::now();
    rows_.emplace_back(current_, ms(last_, now));
    current_ = stage;
    last_ = now;
  }
  std::string report() const {
    std::ostringstream out;
    out << "timings (ms):";
    for (const auto& [stage, t] : rows_)
      if (stage != "done") out << ' ' << stage << ' ' << t << ',';
    out << " total " << ms(start_, Clock::now()) << '\n';
    return out.str();
  }

 private:
  using Clock = std::chrono::steady_clock;
  static long ms(Clock::time_point a, Clock::time_point b) {
    return static_cast<long>(std::chrono::duration_cast<std::chrono::milliseconds>(b - a).count());
  }
  Clock::time_point start_, last_;
  std::string current_ = "loading the simplifier";
  std::vector<std::pair<std::string, long>> rows_;
};

}  // namespace

int run_paint(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("paint needs exactly one MESH file");
  const std::string out = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o", "--rough", "--simplified", "--preview", "--save-camera"},
                         {"--camera", "--model"});

  ExtractRequest request;
  request.mesh_path = args.positional()[0];
  request.view = view_request_from_arguments(args);
  request.options = paint_options_from_arguments(args);
  request.model_path = args.value(kModelOption).value_or(default_model_path());
  request.shade = false;
  StageClock clock;
  StageHooks hooks;
  hooks.progress = [&](int, const char* stage) { clock.next(stage); };
  const Extraction e = *extract(request, hooks);  // never cancelled here
  const Project& project = e.project;
  clock.next("writing");

  save_camera_if_asked(args, project.camera, project.orbit);
  if (const auto p = args.value(kRoughOption)) write_png(*p, e.layers.rough);
  if (const auto p = args.value(kSimplifiedOption)) write_png(*p, e.layers.simplified);
  if (const auto p = args.value(kPreviewOption)) write_png(*p, picks_preview(project));
  save_project(out, project);
  outputs.commit();
  if (args.has(kTimingsOption)) {
    clock.next("");
    std::cerr << clock.report();
  }

  std::size_t outside = 0;
  for (const Region r : e.regions) outside += r == Region::Outside;
  const std::string simplifier =
      project.simplifier_model.empty() ? std::string("none") : project.simplifier_model;
  std::cout << "wrote " << out << ": " << project.polylines.size() << " polylines at mu "
            << project.options.vectorize.mu << " (" << outside << " outside, "
            << project.polylines.size() - outside << " inside), " << project.strokes.num_picked()
            << " picked; simplifier " << simplifier << '\n';
  return 0;
}

}  // namespace suiboku::cli
