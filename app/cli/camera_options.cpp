#include "app/cli/camera_options.hpp"

#include "core/view/camera_io.hpp"

namespace suiboku::cli {

std::vector<Flag> camera_flags() {
  return {{"--azimuth", true},     {"--elevation", true}, {"--distance", true}, {"--fov", true},
          {"--margin", true},      {"--ortho", false},    {"--camera", true},   {"--size", true},
          {"--save-camera", true}, {"--up", true}};
}

UpAxis up_axis_from_arguments(const Arguments& args, const Mesh& mesh) {
  const std::string name = args.value("--up").value_or("auto");
  if (name == "auto") return guess_up_axis(mesh);
  const auto up = parse_up_axis(name);
  if (!up) throw UsageError("--up: '" + name + "' is not one of auto, x, -x, y, -y, z, -z");
  return *up;
}

CameraChoice camera_choice_from_arguments(const Arguments& args, const Mesh& mesh) {
  int width = 1024, height = 1024;
  if (const auto size = args.value("--size")) std::tie(width, height) = parse_size(*size, "--size");

  std::optional<OrbitView> orbit;
  Camera camera;
  if (const auto file = args.value("--camera")) {
    for (const char* flag :
         {"--azimuth", "--elevation", "--distance", "--fov", "--margin", "--ortho", "--up"})
      if (args.has(flag)) throw UsageError(std::string(flag) + " cannot be combined with --camera");
    const CameraFile cf = load_camera_file(*file);
    if (cf.camera) {
      camera = *cf.camera;
      if (args.has("--size") && (camera.width != width || camera.height != height))
        throw UsageError("--size differs from the image size in camera file " + *file);
      orbit = cf.orbit;
    } else {
      orbit = *cf.orbit;
      camera = orbit_camera(*orbit, mesh.center, mesh.radius, mesh.V, width, height);
    }
  } else {
    OrbitView view;
    view.azimuth_deg = args.number("--azimuth", -360.0, 360.0).value_or(view.azimuth_deg);
    view.elevation_deg = args.number("--elevation", -90.0, 90.0).value_or(view.elevation_deg);
    view.distance_radii = args.number("--distance", 1.01, 1000.0).value_or(view.distance_radii);
    if (const auto fov = args.number("--fov", 1.0, 170.0)) {
      view.fov_deg = *fov;
      view.fit_margin = -1.0;  // an explicit field of view is kept, not refitted
      if (args.has("--margin")) throw UsageError("--margin cannot be combined with --fov");
    }
    view.fit_margin = args.number("--margin", 0.0, 0.45).value_or(view.fit_margin);
    if (args.has("--ortho")) view.projection = Projection::Orthographic;
    view.up = up_axis_from_arguments(args, mesh);
    orbit = view;
    camera = orbit_camera(view, mesh.center, mesh.radius, mesh.V, width, height);
  }
  if (const auto save = args.value("--save-camera")) save_camera_file(*save, camera, orbit);
  return {camera, orbit};
}

}  // namespace suiboku::cli
