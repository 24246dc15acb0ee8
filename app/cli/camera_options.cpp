#include "app/cli/camera_options.hpp"

#include "app/cli/cli_options.hpp"
#include "core/view/camera_io.hpp"

namespace suiboku::cli {

ViewRequest view_request_from_arguments(const Arguments& args) {
  ViewRequest r;
  if (const auto size = args.value(kSizeOption))
    std::tie(r.width, r.height) = parse_size(*size, "--size");
  if (const auto file = args.value(kCameraOption)) {
    for (const char* flag :
         {"--azimuth", "--elevation", "--distance", "--fov", "--margin", "--ortho", "--up"})
      if (args.has(flag)) throw UsageError(std::string(flag) + " cannot be combined with --camera");
    const CameraFile cf = load_camera_file(*file);
    r.orbit = cf.orbit;
    r.camera = cf.camera;
    if (cf.camera && args.has(kSizeOption) &&
        (cf.camera->width != r.width || cf.camera->height != r.height))
      throw UsageError("--size differs from the image size in camera file " + *file);
    return r;
  }
  OrbitView view = default_painting_view();
  view.azimuth_deg = args.number(kAzimuthOption).value_or(view.azimuth_deg);
  view.elevation_deg = args.number(kElevationOption).value_or(view.elevation_deg);
  view.distance_radii = args.number(kDistanceOption).value_or(view.distance_radii);
  if (const auto fov = args.number(kFovOption)) {
    view.fov_deg = *fov;
    view.fit_margin = -1.0;  // an explicit field of view is kept, not refitted
    if (args.has(kMarginOption)) throw UsageError("--margin cannot be combined with --fov");
  }
  view.fit_margin = args.number(kMarginOption).value_or(view.fit_margin);
  if (args.has(kOrthoOption)) view.projection = Projection::Orthographic;
  const std::string up = args.choice(kUpOption).value_or(std::string(kUpOption.default_text));
  if (up == "auto") {
    r.guess_up = true;  // from the mesh, in resolve_view
  } else if (const auto axis = parse_up_axis(up)) {
    view.up = *axis;
  } else {
    throw UsageError("--up: '" + up + "' is not one of auto, x, -x, y, -y, z, -z");
  }
  r.orbit = view;
  return r;
}

void save_camera_if_asked(const Arguments& args, const Camera& camera,
                          const std::optional<OrbitView>& orbit) {
  if (const auto save = args.value(kSaveCameraOption)) save_camera_file(*save, camera, orbit);
}

CameraChoice camera_choice_from_arguments(const Arguments& args, const Mesh& mesh) {
  const ViewChoice v = resolve_view(mesh, view_request_from_arguments(args));
  save_camera_if_asked(args, v.camera, v.orbit);
  return {v.camera, v.orbit};
}

}  // namespace suiboku::cli
