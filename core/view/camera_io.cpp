#include "core/view/camera_io.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_fields.hpp"

namespace suiboku {
namespace {

using nlohmann::json;

constexpr int kCameraFileVersion = 1;

double number_field(const json& obj, const std::string& key, const std::string& path,
                    const std::string& source) {
  const auto it = obj.find(key);
  if (it == obj.end()) throw field_error(source, path + key, "missing");
  if (!it->is_number() || !std::isfinite(it->get<double>()))
    throw field_error(source, path + key, "must be a finite number");
  return it->get<double>();
}

Projection projection_field(const json& obj, const std::string& path, const std::string& source) {
  const auto it = obj.find("projection");
  if (it == obj.end()) return Projection::Perspective;
  if (it->is_string() && *it == "perspective") return Projection::Perspective;
  if (it->is_string() && *it == "orthographic") return Projection::Orthographic;
  throw field_error(source, path + "projection", "must be \"perspective\" or \"orthographic\"");
}

OrbitView parse_orbit(const json& o, const std::string& source) {
  if (!o.is_object()) throw field_error(source, "orbit", "must be an object");
  OrbitView v;
  const std::string p = "orbit.";
  v.azimuth_deg = number_field(o, "azimuth_deg", p, source);
  v.elevation_deg = number_field(o, "elevation_deg", p, source);
  if (o.contains("distance_radii")) v.distance_radii = number_field(o, "distance_radii", p, source);
  if (o.contains("fov_deg")) v.fov_deg = number_field(o, "fov_deg", p, source);
  if (o.contains("fit_margin")) v.fit_margin = number_field(o, "fit_margin", p, source);
  v.projection = projection_field(o, p, source);
  // Files written before the up axis was a choice were all y-up.
  if (o.contains("up")) {
    const auto up = o["up"].is_string() ? parse_up_axis(o["up"].get<std::string>()) : std::nullopt;
    if (!up) throw field_error(source, "orbit.up", "must be one of x, -x, y, -y, z, -z");
    v.up = *up;
  }
  if (!(v.distance_radii > 1.0))
    throw field_error(source, "orbit.distance_radii",
                      "must be > 1 (the eye must be outside the model)");
  if (!(v.fov_deg > 0.0 && v.fov_deg < 180.0))
    throw field_error(source, "orbit.fov_deg", "must be in (0, 180)");
  if (!(v.fit_margin < 0.5)) throw field_error(source, "orbit.fit_margin", "must be < 0.5");
  return v;
}

Camera parse_explicit(const json& j, const std::string& source) {
  Camera c;
  c.projection = projection_field(j, "", source);
  const double w = number_field(j, "width", "", source), h = number_field(j, "height", "", source);
  if (w != std::floor(w) || w < 1 || w > 32768)
    throw field_error(source, "width", "must be an integer in [1, 32768]");
  if (h != std::floor(h) || h < 1 || h > 32768)
    throw field_error(source, "height", "must be an integer in [1, 32768]");
  c.width = static_cast<int>(w);
  c.height = static_cast<int>(h);
  c.focal_px = number_field(j, "focal_px", "", source);
  if (!(c.focal_px > 0.0)) throw field_error(source, "focal_px", "must be > 0");
  const auto pp = j.find("principal_px");
  if (pp == j.end()) {
    c.principal_px = Eigen::Vector2d(0.5 * c.width, 0.5 * c.height);
  } else {
    if (!pp->is_array() || pp->size() != 2 || !(*pp)[0].is_number() || !(*pp)[1].is_number())
      throw field_error(source, "principal_px", "must be an array of 2 numbers");
    c.principal_px = Eigen::Vector2d((*pp)[0].get<double>(), (*pp)[1].get<double>());
  }
  const json& m = j.at("world_to_camera");
  if (!m.is_array() || m.size() != 4)
    throw field_error(source, "world_to_camera", "must be 4 rows of 4 numbers");
  for (int r = 0; r < 4; ++r) {
    const json& row = m[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != 4)
      throw field_error(source, "world_to_camera[" + std::to_string(r) + "]", "must be 4 numbers");
    for (int k = 0; k < 4; ++k) {
      const json& x = row[static_cast<std::size_t>(k)];
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        throw field_error(source,
                          "world_to_camera[" + std::to_string(r) + "][" + std::to_string(k) + "]",
                          "must be a finite number");
      c.world_to_camera(r, k) = x.get<double>();
    }
  }
  const Eigen::Matrix3d R = c.world_to_camera.topLeftCorner<3, 3>();
  if (!(R * R.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || R.determinant() < 0.0 ||
      !c.world_to_camera.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)))
    throw field_error(source, "world_to_camera",
                      "must be a rigid transform (a rotation and a translation, last row 0 0 0 1)");
  return c;
}

}  // namespace

CameraFile parse_camera_json(const std::string& text, const std::string& source) {
  const json j = parse_json_document(text, source);
  if (!j.is_object()) throw file_error(source, "must be a JSON object");
  const auto version = j.find("suiboku_camera");
  if (version == j.end() || !version->is_number_integer())
    throw field_error(source, "suiboku_camera", "missing or not an integer (the file version)");
  if (version->get<int>() > kCameraFileVersion || version->get<int>() < 1)
    throw field_error(source, "suiboku_camera",
                      "version " + std::to_string(version->get<int>()) +
                          " is not supported (this build reads 1)");
  CameraFile out;
  if (j.contains("orbit")) out.orbit = parse_orbit(j["orbit"], source);
  if (j.contains("world_to_camera")) out.camera = parse_explicit(j, source);
  if (!out.orbit && !out.camera)
    throw file_error(source, "has neither \"world_to_camera\" nor \"orbit\"");
  return out;
}

CameraFile load_camera_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path.string(), "cannot be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_camera_json(ss.str(), path.string());
}

std::string camera_to_json(const Camera& camera, const std::optional<OrbitView>& orbit) {
  const auto proj = [](Projection p) {
    return p == Projection::Perspective ? "perspective" : "orthographic";
  };
  json j;
  j["suiboku_camera"] = kCameraFileVersion;
  j["projection"] = proj(camera.projection);
  j["width"] = camera.width;
  j["height"] = camera.height;
  j["focal_px"] = camera.focal_px;
  j["principal_px"] = {camera.principal_px.x(), camera.principal_px.y()};
  json m = json::array();
  for (int r = 0; r < 4; ++r)
    m.push_back({camera.world_to_camera(r, 0), camera.world_to_camera(r, 1),
                 camera.world_to_camera(r, 2), camera.world_to_camera(r, 3)});
  j["world_to_camera"] = m;
  if (orbit) {
    j["orbit"] = {
        {"azimuth_deg", orbit->azimuth_deg},         {"elevation_deg", orbit->elevation_deg},
        {"distance_radii", orbit->distance_radii},   {"fov_deg", orbit->fov_deg},
        {"fit_margin", orbit->fit_margin},           {"projection", proj(orbit->projection)},
        {"up", std::string(up_axis_name(orbit->up))}};
  }
  return j.dump(2) + "\n";
}

void save_camera_file(const std::filesystem::path& path, const Camera& camera,
                      const std::optional<OrbitView>& orbit) {
  write_file_atomically(path, camera_to_json(camera, orbit));
}

}  // namespace suiboku
