// suiboku-cli paint MESH [camera options] [--mu 160] [--pick outside|all|none]
//   [--simplifier neural|none] [--model PATH] [--threshold T] -o PROJECT.suiboku
//   [--rough OUT.png] [--simplified OUT.png] [--preview OUT.png]
// The headless Extract: lines → simplifier → vectorize → inside / outside → default picks, saved
// as a project (core/pipeline/paint_pipeline.hpp, core/pipeline/project.hpp).
#include <iostream>

#include "app/cli/camera_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "core/io/file_hash.hpp"
#include "core/io/image_io.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/pipeline/paint_pipeline.hpp"
#include "core/pipeline/project.hpp"
#include "core/vectorize/polylines_io.hpp"

namespace suiboku::cli {

int run_paint(int argc, char** argv) {
  std::vector<Flag> flags = camera_flags();
  flags.insert(flags.end(), {{"-o", true},
                             {"--mu", true},
                             {"--pick", true},
                             {"--simplifier", true},
                             {"--model", true},
                             {"--threshold", true},
                             {"--rough", true},
                             {"--simplified", true},
                             {"--preview", true}});
  const Arguments args(argc, argv, 2, flags);
  if (args.positional().size() != 1) throw UsageError("paint needs exactly one MESH file");
  const std::string out = args.required("-o");
  CommandOutputs outputs(args, {"-o", "--rough", "--simplified", "--preview", "--save-camera"},
                               {"--camera", "--model"});

  PaintOptions options;
  options.vectorize.mu =
      static_cast<float>(args.number("--mu", 1.0, 10000.0).value_or(options.vectorize.mu));
  if (const auto pick = args.value("--pick")) {
    const auto p = parse_default_pick(*pick);
    if (!p) throw UsageError("--pick: '" + *pick + "' is not one of outside, all, none");
    options.pick = *p;
  }
  if (const auto mode = args.value("--simplifier")) {
    const auto m = parse_simplifier_mode(*mode);
    if (!m) throw UsageError("--simplifier: '" + *mode + "' is not one of neural, none");
    options.simplifier = *m;
  }
  if (options.simplifier == SimplifierMode::None &&
      (args.has("--model") || args.has("--threshold")))
    throw UsageError("--model and --threshold need --simplifier neural");
  if (const auto t = args.number("--threshold", 0.0, 1.0))
    options.simplifier_threshold = static_cast<float>(*t);

  const std::string mesh_path = args.positional()[0];
  const Mesh mesh = load_mesh(mesh_path);
  const CameraChoice cam = camera_choice_from_arguments(args, mesh);
  const Curvature curv = compute_curvature(mesh);

  // Loaded before the long stages, so a bad model fails fast; never replaced by a fallback.
  std::unique_ptr<Simplifier> simplifier;
  const std::string model = args.value("--model").value_or(SUIBOKU_DEFAULT_MODEL);
  if (options.simplifier == SimplifierMode::Neural)
    simplifier = std::make_unique<Simplifier>(model);

  const PaintResult result = paint(mesh, curv, cam.camera, options, simplifier.get());
  Project project;
  project.mesh_path = mesh_path;
  project.mesh_sha256 = sha256_file(mesh_path);
  project.camera = cam.camera;
  project.orbit = cam.orbit;
  project.simplifier_model = simplifier ? model : "";
  project.options = options;
  project.polylines = result.polylines;
  project.strokes = result.strokes;

  if (const auto p = args.value("--rough")) write_png(*p, result.rough);
  if (const auto p = args.value("--simplified")) write_png(*p, result.simplified);
  if (const auto p = args.value("--preview")) {
    std::vector<bool> faded;
    std::vector<Polyline2D> shapes;
    for (const Stroke& s : result.strokes.strokes) {
      shapes.push_back(s.shape);
      faded.push_back(!s.picked);
    }
    write_png(*p, draw_polylines_coloured(shapes, cam.camera.width, cam.camera.height, &faded));
  }
  save_project(out, project);

  outputs.commit();
  std::size_t outside = 0;
  for (const Region r : result.regions) outside += r == Region::Outside;
  std::cout << "wrote " << out << ": " << result.polylines.size() << " polylines at mu "
            << options.vectorize.mu << " (" << outside << " outside, "
            << result.polylines.size() - outside << " inside), " << result.strokes.num_picked()
            << " picked; simplifier " << (simplifier ? model : "none") << '\n';
  return 0;
}

}  // namespace suiboku::cli
