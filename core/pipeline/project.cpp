#include "core/pipeline/project.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "core/base/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/file_hash.hpp"
#include "core/io/json_fields.hpp"
#include "core/io/text_file.hpp"
#include "core/strokes/stroke_bounds.hpp"
#include "core/strokes/stroke_edits.hpp"
#include "core/view/camera_io.hpp"

namespace suiboku {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json points_json(const std::vector<Eigen::Vector2f>& points) {
  json a = json::array();
  for (const auto& p : points) a.push_back({p.x(), p.y()});
  return a;
}

std::vector<Eigen::Vector2f> read_points(const Fields& f, const std::string& key) {
  const json& a = f.array(key);
  std::vector<Eigen::Vector2f> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const json& p = a[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw f.error(key + "[" + std::to_string(i) + "]", "must be a pair of numbers [x, y]");
    const double x = p[0].get<double>(), y = p[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y))
      throw f.error(key + "[" + std::to_string(i) + "]", "must be finite");
    out.emplace_back(static_cast<float>(x), static_cast<float>(y));
  }
  if (out.empty()) throw f.error(key, "must hold at least one point");
  return out;
}

json options_json(const PaintOptions& o) {
  json types = json::array();
  for (int t = 0; t < kLineTypeCount; ++t)
    if (o.lines.types.has(static_cast<LineType>(t)))
      types.push_back(std::string(line_type_name(static_cast<LineType>(t))));
  return {
      {"lines",
       {{"types", types},
        {"sc_threshold", o.lines.sc_threshold},
        {"sc_fade", o.lines.sc_fade},
        {"ar_threshold", o.lines.ar_threshold},
        {"fade", o.lines.fade},
        {"trim_contours", o.lines.trim_contours},
        {"crease_angle_deg", o.lines.crease_angle_deg},
        {"ar_min_ndotv", o.lines.ar_min_ndotv}}},
      {"simplifier",
       {{"mode", std::string(simplifier_mode_name(o.simplifier))},
        {"threshold", o.simplifier_threshold ? json(*o.simplifier_threshold) : json(nullptr)}}},
      {"vectorize",
       {{"mu", o.vectorize.mu},
        {"min_length_px", o.vectorize.min_length_px},
        {"max_corner_angle_deg", o.vectorize.corners.max_angle_deg},
        {"min_corner_spacing_px", o.vectorize.corners.min_spacing_px},
        {"spur_length_px", o.vectorize.skeleton.spur_length_px}}},
      {"silhouette",
       {{"max_distance_px", o.silhouette.max_distance_px},
        {"min_fraction", o.silhouette.min_fraction}}},
      {"pick", std::string(default_pick_name(o.pick))},
      {"painter",
       {{"detail", o.selection.detail},
        {"min_fragment_mm", o.min_fragment_mm},
        {"join_max_gap_px", o.outline_join.max_gap_px},
        {"outline_max_turn_deg", o.outline_join.max_turn_deg},
        {"inner_max_turn_deg", o.inner_join.max_turn_deg}}},
      {"thickness", {{"t_min", o.thickness.t_min}, {"t_max", o.thickness.t_max}}},
      {"style",
       {{"ink", std::string(ink_style_name(o.style.ink))},
        {"dipped_ratio", o.style.dipped_ratio},
        {"dip_time_s", o.style.dip_time_s}}},
  };
}

StrokeStyle read_style(const Fields& f, const std::string& ink_key) {
  StrokeStyle s;
  s.ink = f.name<InkStyle>(ink_key, parse_ink_style,
                           "noutan-gradient, noutan-thick, noutan-light, kasure");
  s.dipped_ratio = f.real(kDippedRatioOption);
  s.dip_time_s = f.real(kDipTimeOption);
  return s;
}

Thickness read_thickness(const Fields& f) {
  // The widths the stroke panel offers (core/strokes/strokes.hpp): a wider stroke is no brush's.
  Thickness t{f.real(kTMinOption), f.real(kTMaxOption)};
  if (t.t_min > t.t_max) throw f.error("t_min", "must not exceed t_max");
  return t;
}

// The painter's scale of the strokes; projects written before it have none (their pick is
// never "auto").
void read_painter_options(const Fields& f, PaintOptions& o) {
  o.selection.detail = f.real(kDetailOption);
  o.min_fragment_mm = f.real(kMinFragmentOption);
  o.outline_join.max_gap_px = o.inner_join.max_gap_px = f.real(JoinOptions::kGapOption);
  o.outline_join.max_turn_deg = f.real(JoinOptions::kOutlineTurnOption);
  o.inner_join.max_turn_deg = f.real(JoinOptions::kInnerTurnOption);
}

PaintOptions read_options(const Fields& f) {
  PaintOptions o;
  const Fields l = f.object("lines");
  o.lines.types = {};
  const json& types = l.array("types");
  for (const json& t : types) {
    const auto type = t.is_string() ? parse_line_type(t.get<std::string>()) : std::nullopt;
    if (!type) throw l.error("types", "entries must be oc, sc, ar, boundary or crease");
    o.lines.types.add(*type);
  }
  o.lines.sc_threshold = l.real(kScThresholdOption);
  o.lines.sc_fade = l.real(kScFadeOption);
  o.lines.ar_threshold = l.real(kArThresholdOption);
  o.lines.fade = l.boolean("fade");
  o.lines.trim_contours = l.boolean("trim_contours");
  o.lines.crease_angle_deg = l.real(kCreaseAngleOption);
  o.lines.ar_min_ndotv = l.real(kArMinNdotVOption);

  const Fields s = f.object("simplifier");
  o.simplifier = s.name<SimplifierMode>(kSimplifierOption, parse_simplifier_mode);
  if (!s.get("threshold").is_null()) o.simplifier_threshold = s.real(kSimplifierThresholdOption);

  const Fields v = f.object("vectorize");
  o.vectorize.mu = v.real(kMuOption);
  o.vectorize.min_length_px = v.real(kMinLengthOption);
  o.vectorize.corners.max_angle_deg = v.real(kMaxCornerAngleOption);
  o.vectorize.corners.min_spacing_px = static_cast<int>(v.integer(kMinCornerSpacingOption));
  o.vectorize.skeleton.spur_length_px = static_cast<int>(v.integer(kSpurLengthOption));

  const Fields h = f.object("silhouette");
  o.silhouette.max_distance_px = h.real(kSilhouetteDistanceOption);
  o.silhouette.min_fraction = h.real(kSilhouetteFractionOption);
  o.pick = f.name<DefaultPick>(kPickOption, parse_default_pick);
  if (f.has("painter") || o.pick == DefaultPick::Auto) read_painter_options(f.object("painter"), o);
  o.thickness = read_thickness(f.object("thickness"));
  o.style = read_style(f.object("style"), "ink");
  return o;
}

json painting_json(const PaintingSettings& p) {
  const InkOptions& i = p.ink;
  return {{"paper",
           {{"width_mm", p.paper.width_mm},
            {"height_mm", p.paper.height_mm},
            {"margin_mm", p.paper.margin_mm}}},
          {"ink",
           {{"c1", i.c1},
            {"c2", i.c2},
            {"c3", i.c3},
            {"light_tone", i.light_tone},
            {"thick_tone", i.thick_tone},
            {"spend_area_mm2", i.spend_area_mm2},
            {"bristles", i.bristles},
            {"dry_onset", i.dry_onset}}},
          {"seed", p.seed}};
}

PaintingSettings read_painting(const Fields& f) {
  PaintingSettings p;
  const Fields paper = f.object("paper");
  p.paper.width_mm = paper.real(kPaperWidthOption);
  p.paper.height_mm = paper.real(kPaperHeightOption);
  p.paper.margin_mm = paper.real(kPaperMarginOption);
  if (2.0f * p.paper.margin_mm >= std::min(p.paper.width_mm, p.paper.height_mm))
    throw paper.error("margin_mm", "leaves no room to paint");
  const Fields ink = f.object("ink");
  p.ink.c1 = ink.real(kInkC1Option);
  p.ink.c2 = ink.real(kInkC2Option);
  p.ink.c3 = ink.real(kInkC3Option);
  p.ink.light_tone = ink.real(kLightToneOption);
  p.ink.thick_tone = ink.real(kThickToneOption);
  p.ink.spend_area_mm2 = ink.real(kSpendAreaOption);
  p.ink.bristles = static_cast<int>(ink.integer(kBristlesOption));
  p.ink.dry_onset = ink.real(kDryOnsetOption);
  p.seed = static_cast<std::uint64_t>(f.integer("seed", 0, (1LL << 53)));
  return p;
}

json polyline_json(const Polyline2D& p) {
  return {{"closed", p.closed}, {"points", points_json(p.points)}};
}

// The stored form of the mesh path: relative to the project's folder when it lies below it,
// else absolute with the relative path beside it.
json stored_mesh(const Project& p, const fs::path& project_file) {
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(fs::absolute(project_file, ec).parent_path(), ec);
  const fs::path abs = fs::weakly_canonical(fs::absolute(p.mesh_path, ec), ec);
  const fs::path rel = abs.lexically_relative(base);
  if (!rel.empty() && *rel.begin() != "..")
    return {{"path", rel.generic_string()}, {"sha256", p.mesh_sha256}};
  json j = {{"path", abs.generic_string()}, {"sha256", p.mesh_sha256}};
  if (!rel.empty()) j["relative_path"] = rel.generic_string();
  return j;
}

// The mesh's path and where to look for it, relative to the project's folder first.
std::vector<fs::path> read_mesh(const Fields& root, const fs::path& project_file, Project& p) {
  const Fields mesh = root.object("mesh");
  const fs::path stored = mesh.string("path");
  if (stored.empty()) throw mesh.error("path", "must not be empty");
  const fs::path folder = fs::absolute(project_file).parent_path();
  p.mesh_path = stored.is_absolute() ? stored : folder / stored;
  p.mesh_sha256 = mesh.string("sha256");
  if (p.mesh_sha256.size() != 64 ||
      p.mesh_sha256.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw mesh.error("sha256", "must be 64 lowercase hex digits");
  std::vector<fs::path> candidates;
  if (mesh.has("relative_path")) {
    const fs::path rel = mesh.string("relative_path");
    if (rel.empty() || rel.is_absolute()) throw mesh.error("relative_path", "must be relative");
    candidates.push_back(folder / rel);
  }
  candidates.push_back(p.mesh_path);
  if (stored.has_filename()) candidates.push_back(folder / stored.filename());
  return candidates;
}

// The model view's pan and zoom; the framed view when the project predates them.
void read_view(const Fields& root, Project& p) {
  if (!root.has("view")) return;
  const Fields view = root.object("view");
  const json& pan = view.array("pan");
  if (pan.size() != 2 || !pan[0].is_number() || !pan[1].is_number())
    throw view.error("pan", "must be two numbers");
  p.pan = {pan[0].get<double>(), pan[1].get<double>()};
  if (!p.pan.allFinite() || p.pan.cwiseAbs().maxCoeff() > 100.0)
    throw view.error("pan", "must be finite, within ±100 image sizes");
  p.zoom = view.number("zoom", 0.25, 8.0);  // zoom_by_wheel's range
}

Project parse_project(const std::string& text, const fs::path& project_file,
                      std::vector<fs::path>& mesh_candidates);

}  // namespace

std::string project_to_json(const Project& p, const fs::path& project_file) {
  json j;
  j["suiboku_project"] = kProjectVersion;
  j["mesh"] = stored_mesh(p, project_file);
  j["camera"] = json::parse(camera_to_json(p.camera, p.orbit));
  j["view"] = {{"pan", {p.pan.x(), p.pan.y()}}, {"zoom", p.zoom}};
  j["simplifier_model"] = p.simplifier_model;
  j["options"] = options_json(p.options);
  j["painting"] = painting_json(p.painting);
  json polylines = json::array();
  for (const Polyline2D& line : p.polylines) polylines.push_back(polyline_json(line));
  j["polylines"] = polylines;
  json items = json::array();
  for (const Stroke& s : p.strokes.strokes)
    items.push_back({{"id", s.id},
                     {"closed", s.shape.closed},
                     {"points", points_json(s.shape.points)},
                     {"picked", s.picked},
                     {"region", std::string(region_name(s.region))},
                     {"origin", std::string(stroke_origin_name(s.origin))},
                     {"t_min", s.thickness.t_min},
                     {"t_max", s.thickness.t_max},
                     {"style", std::string(ink_style_name(s.style.ink))},
                     {"dipped_ratio", s.style.dipped_ratio},
                     {"dip_time_s", s.style.dip_time_s},
                     {"salience", s.salience}});
  j["strokes"] = {{"next_id", p.strokes.next_id}, {"items", items}};
  return j.dump(1) + "\n";
}

Project project_from_json(const std::string& text, const fs::path& project_file) {
  std::vector<fs::path> candidates;
  return parse_project(text, project_file, candidates);
}

namespace {

Project parse_project(const std::string& text, const fs::path& project_file,
                      std::vector<fs::path>& mesh_candidates) {
  const std::string file = project_file.string();
  const json j = parse_json_document(text, file);
  const Fields root(j, file, "");
  const json& version = root.get("suiboku_project");
  if (!version.is_number_integer()) throw root.error("suiboku_project", "must be an integer");
  if (version.get<long long>() > kProjectVersion)
    throw root.error("suiboku_project", "version " + std::to_string(version.get<long long>()) +
                                            " is newer than this Suiboku reads (" +
                                            std::to_string(kProjectVersion) + "): update Suiboku");
  if (version.get<long long>() < 1) throw root.error("suiboku_project", "must be at least 1");

  Project p;
  mesh_candidates = read_mesh(root, project_file, p);

  const CameraFile cam = parse_camera_json(root.get("camera").dump(), file + ": camera");
  if (!cam.camera) throw root.error("camera", "must hold an explicit camera (world_to_camera, …)");
  p.camera = *cam.camera;
  p.orbit = cam.orbit;
  read_view(root, p);
  p.simplifier_model = root.string("simplifier_model");
  p.options = read_options(root.object("options"));
  p.painting = read_painting(root.object("painting"));
  p.options.paper = p.painting.paper;

  const json& polylines = root.array("polylines");
  for (std::size_t i = 0; i < polylines.size(); ++i) {
    const Fields f(polylines[i], file, "polylines[" + std::to_string(i) + "]");
    p.polylines.push_back({read_points(f, "points"), f.boolean("closed")});
  }

  const Fields strokes = root.object("strokes");
  const json& items = strokes.array("items");
  std::uint64_t max_id = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Fields f(items[i], file, "strokes.items[" + std::to_string(i) + "]");
    Stroke s;
    s.id = static_cast<std::uint64_t>(f.integer("id", 1, (1LL << 53)));
    if (p.strokes.find(s.id)) throw f.error("id", "is used by another stroke");
    max_id = std::max(max_id, s.id);
    s.shape = {read_points(f, "points"), f.boolean("closed")};
    s.picked = f.boolean("picked");
    s.region = f.name<Region>("region", parse_region, "outside, inside");
    s.origin = f.name<StrokeOrigin>("origin", parse_stroke_origin, "vectorized, drawn");
    s.thickness = read_thickness(f);
    s.style = read_style(f, "style");
    // Strokes saved before the automatic selection have no strength: they count as full.
    if (f.has("salience")) s.salience = f.real("salience", 0.0, 1.0);
    p.strokes.strokes.push_back(std::move(s));
  }
  p.strokes.next_id = static_cast<std::uint64_t>(strokes.integer("next_id", 1, (1LL << 53)));
  if (p.strokes.next_id <= max_id) throw strokes.error("next_id", "must exceed every stroke id");
  check_stroke_bounds(p.strokes, p.camera.width, p.camera.height, file);
  return p;
}

}  // namespace

void save_project(const fs::path& path, const Project& project) {
  write_file_atomically(path, project_to_json(project, path));
}

MeshCheck check_project_mesh(const fs::path& project_file, const fs::path& mesh,
                             const std::string& sha256) {
  std::error_code ec;
  if (!fs::is_regular_file(mesh, ec))
    return {MeshStatus::Missing, project_file.string() + ": mesh.path: " + mesh.string() +
                                     " is missing (recorded sha256 " + sha256 + ")"};
  const std::string now = sha256_file(mesh);
  if (now == sha256) return {};
  return {MeshStatus::Changed, project_file.string() + ": mesh.sha256: " + mesh.string() +
                                   " has changed since the project was saved (recorded " + sha256 +
                                   ", now " + now + ")"};
}

LoadedProject load_project(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw file_error(path.string(), "no such file");
  if (fs::is_directory(path, ec)) throw file_error(path.string(), "is a directory, not a project");
  std::vector<fs::path> candidates;
  LoadedProject out{parse_project(read_text_file(path), path, candidates), {}, {}};
  Project& p = out.project;
  // The first candidate with the recorded hash; else the first that is there.
  std::optional<std::pair<fs::path, MeshCheck>> first_there;
  for (const fs::path& c : candidates) {
    MeshCheck check = check_project_mesh(path, c, p.mesh_sha256);
    if (check.status == MeshStatus::Found) {
      p.mesh_path = c;
      out.mesh = check;
      return out;
    }
    if (check.status == MeshStatus::Changed && !first_there) first_there.emplace(c, check);
  }
  if (first_there)
    std::tie(p.mesh_path, out.mesh) = *first_there;
  else
    out.mesh = check_project_mesh(path, p.mesh_path, p.mesh_sha256);  // missing: no hashing
  out.warnings.push_back(out.mesh.warning);
  return out;
}

}  // namespace suiboku
