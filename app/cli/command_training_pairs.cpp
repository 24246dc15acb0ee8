// suiboku-cli training-pairs MESH --views N [--seed S] [--size PX] [--prefix NAME] -o DIR
// Writes DIR/NAME_VVV_input.png (rough drawing) and DIR/NAME_VVV_target.png (computed clean
// drawing) for N random views: the simplifier's training data (core/simplify/training_pairs.hpp).
#include <filesystem>
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/commands.hpp"
#include "core/base/error.hpp"
#include "core/io/image_io.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/simplify/training_pairs.hpp"

namespace suiboku::cli {

int run_training_pairs(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("training-pairs needs exactly one MESH file");
  const std::filesystem::path dir = args.required(kOutputOption);
  const int views =
      static_cast<int>(args.number(kViewsOption).value_or(kViewsOption.range.default_value));
  const auto seed =
      static_cast<unsigned>(args.number(kSeedOption).value_or(kSeedOption.range.default_value));
  int width = 1024, height = 1024;
  if (const auto size = args.value(kSizeOption))
    std::tie(width, height) = parse_size(*size, "--size");
  const std::filesystem::path mesh_path = args.positional()[0];
  const std::string prefix = args.value(kPrefixOption).value_or(mesh_path.stem().string());
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw file_error(dir.string(), "output directory does not exist");

  const Mesh mesh = load_mesh(mesh_path);
  const TrainingPairRenderer renderer(mesh);
  std::mt19937 rng(seed);
  for (int i = 0; i < views; ++i) {
    const OrbitView view = random_training_view(rng);
    const Camera camera = orbit_camera(view, mesh.center, mesh.radius, mesh.V, width, height);
    const TrainingPair pair = renderer.render(camera);
    char name[64];
    std::snprintf(name, sizeof name, "_%03d_", i);
    write_png(dir / (prefix + name + "input.png"), pair.input);
    write_png(dir / (prefix + name + "target.png"), pair.target);
  }
  std::cout << "wrote " << views << " pairs for " << mesh_path.string() << " to " << dir.string()
            << '\n';
  return 0;
}

}  // namespace suiboku::cli
