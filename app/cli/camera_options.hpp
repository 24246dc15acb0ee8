// The camera flags shared by the CLI's commands:
//   --azimuth DEG --elevation DEG --distance RADII --fov DEG --margin F --ortho | --camera FILE
//   --size W[xH]  --save-camera FILE  --up auto|x|-x|y|-y|z|-z (auto: guess_up_axis,
//   core/view/up_axis.hpp)
#pragma once

#include <optional>
#include <vector>

#include "app/cli/arguments.hpp"
#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"

namespace suiboku::cli {

std::vector<Flag> camera_flags();

struct CameraChoice {
  Camera camera;
  std::optional<OrbitView> orbit;  // when the camera came from an orbit view
};

// --up's axis for `mesh`.
UpAxis up_axis_from_arguments(const Arguments& args, const Mesh& mesh);

// Builds the camera the flags ask for around `mesh`, saving it when --save-camera is given.
CameraChoice camera_choice_from_arguments(const Arguments& args, const Mesh& mesh);
inline Camera camera_from_arguments(const Arguments& args, const Mesh& mesh) {
  return camera_choice_from_arguments(args, mesh).camera;
}

}  // namespace suiboku::cli
