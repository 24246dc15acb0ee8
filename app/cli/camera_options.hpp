// The camera flags shared by the CLI's commands:
//   --azimuth DEG --elevation DEG --distance RADII --fov DEG --margin F --ortho | --camera FILE
//   --size W[xH]  --save-camera FILE
#pragma once

#include <vector>

#include "app/cli/arguments.hpp"
#include "core/camera.hpp"
#include "core/mesh.hpp"

namespace suiboku::cli {

std::vector<Flag> camera_flags();

// Builds the camera the flags ask for around `mesh`, saving it when --save-camera is given.
Camera camera_from_arguments(const Arguments& args, const Mesh& mesh);

}  // namespace suiboku::cli
