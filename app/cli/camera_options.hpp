// The camera flags shared by the CLI's commands:
//   --azimuth DEG --elevation DEG --distance RADII --fov DEG --margin F --ortho | --camera FILE
//   --size W[xH]  --save-camera FILE  --up auto|x|-x|y|-y|z|-z (auto, the default: guessed from
//   the mesh, core/view/up_axis.hpp)
#pragma once

#include <optional>
#include <vector>

#include "app/cli/arguments.hpp"
#include "core/mesh/mesh.hpp"
#include "core/pipeline/view_camera.hpp"
#include "core/view/camera.hpp"

namespace suiboku::cli {

struct CameraChoice {
  Camera camera;
  std::optional<OrbitView> orbit;  // when the camera came from an orbit view
};

// The view the flags ask for (an orbit, or a camera file), before the mesh is known.
ViewRequest view_request_from_arguments(const Arguments& args);
// Writes the camera file --save-camera asks for, if it does.
void save_camera_if_asked(const Arguments& args, const Camera& camera,
                          const std::optional<OrbitView>& orbit);
// Builds the camera the flags ask for around `mesh`, saving it when --save-camera is given.
CameraChoice camera_choice_from_arguments(const Arguments& args, const Mesh& mesh);
inline Camera camera_from_arguments(const Arguments& args, const Mesh& mesh) {
  return camera_choice_from_arguments(args, mesh).camera;
}

}  // namespace suiboku::cli
