// Camera files: a small JSON document holding either an explicit camera (world→camera 4×4,
// focal length and principal point in pixels, image size, projection) or an orbit view to be
// resolved against a mesh, or both (saving writes both when the camera came from an orbit).
//
//   { "suiboku_camera": 1, "projection": "perspective", "width": 1024, "height": 1024,
//     "focal_px": 1800.0, "principal_px": [512, 512], "world_to_camera": [[...4], ...4 rows],
//     "orbit": { "azimuth_deg": 30, "elevation_deg": 10, "distance_radii": 4, "fov_deg": 30,
//                "fit_margin": 0.05 } }
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/view/camera.hpp"

namespace suiboku {

struct CameraFile {
  std::optional<Camera> camera;    // explicit camera, when the file has one
  std::optional<OrbitView> orbit;  // orbit parameters, when the file has them
};

// Throws Error naming the file and the field on malformed input.
CameraFile load_camera_file(const std::filesystem::path& path);
CameraFile parse_camera_json(const std::string& text, const std::string& source);
std::string camera_to_json(const Camera& camera, const std::optional<OrbitView>& orbit);
void save_camera_file(const std::filesystem::path& path, const Camera& camera,
                      const std::optional<OrbitView>& orbit);

}  // namespace suiboku
