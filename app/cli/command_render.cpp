// suiboku-cli render MESH [camera options] -o OUT.png: the shaded model from the same camera.
#include <iostream>

#include "app/cli/camera_options.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "core/io/image_io.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/view/shading.hpp"

namespace suiboku::cli {

int run_render(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("render needs exactly one MESH file");
  const std::string out_png = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o", "--save-camera"}, {"--camera"});
  const Mesh mesh = load_mesh(args.positional()[0]);
  const Camera camera = camera_from_arguments(args, mesh);
  write_png(out_png, render_shaded(mesh, camera));
  outputs.commit();
  std::cout << "wrote " << out_png << " (" << camera.width << "x" << camera.height << ")\n";
  return 0;
}

}  // namespace suiboku::cli
