// The project file (.suiboku): one JSON document with a schema version that holds everything a
// painting needs to be reopened exactly — the mesh (path and SHA-256), the camera, every
// parameter of the pipeline (line thresholds, simplifier, μ, silhouette, default pick, the
// painter's scale — detail, fragment length, joining — thickness, style), the vectorizer's
// polylines and the edited strokes (each with its strength, "salience").
//
//   { "suiboku_project": 1, "mesh": {"path": "bunny.ply", "sha256": "…"}, "camera": {…},
//     "view": {"pan": [x, y], "zoom": z},
//     "simplifier_model": "…/simplifier.onnx", "options": {…},
//     "painting": {"paper": {"width_mm", "height_mm", "margin_mm"}, "ink": {"c1", …}, "seed"},
//     "polylines": [{"closed": false, "points": [[x, y], …]}, …],
//     "strokes": {"next_id": 42, "items": [{"id", "points", "closed", "picked", "region",
//                 "origin", "t_min", "t_max", "style", "dipped_ratio", "dip_time_s"}, …]} }
//
// The mesh path is stored relative to the project file's folder when the mesh lies under it (so a
// folder can be moved whole), absolute otherwise — then with its path relative to the project's
// folder beside it ("relative_path", "../models/bunny.ply"), so a project and its mesh moved
// together are found again. Loading looks for the mesh relative to the project first: the
// relative path, then the stored path, then the mesh's file name beside the project; the first
// with the recorded SHA-256 wins, else the first that exists. "view" (the model view's pan and
// zoom over the orbit, core/pipeline/view_camera.hpp) is optional: older projects read as the
// framed view. Loading validates every field: a missing field, a wrong type, a value out of range
// or a newer schema version is an Error naming the file and the field. A mesh whose SHA-256
// changed (or that is missing) is a warning naming the file and both hashes — the strokes are
// still the artist's work. Saving is atomic.
//
// Inputs   a .suiboku path, or its JSON text and the path it lives at; a Project (mesh path and
//          SHA-256, Camera, options, polylines and strokes in image px)
// Outputs  load_project: a LoadedProject (the mesh found, warnings); project_to_json: JSON text;
//          project_from_json: a Project; save_project writes the file atomically
// Errors   Error naming the file and the field for an invalid project, the file alone when it is
//          missing, a folder, unreadable or unwritable; a missing or changed mesh only warns
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/ink/ink_model.hpp"
#include "core/ink/paper.hpp"
#include "core/pipeline/paint_pipeline.hpp"
#include "core/view/camera.hpp"

namespace suiboku {

inline constexpr int kProjectVersion = 1;

// How the picked strokes become a painting (core/ink/ink_painting.hpp): the paper and the ink
// model.
struct PaintingSettings {
  PaperLayout paper;
  InkOptions ink;
  std::uint64_t seed = 1;  // paper texture and bristles
};

struct Project {
  std::filesystem::path mesh_path;  // absolute, or relative to the working directory
  std::string mesh_sha256;
  Camera camera;
  std::optional<OrbitView> orbit;
  // The image-plane pan and the zoom over the orbit's framed view (view_camera()): with `orbit`
  // they give `camera` again.
  Eigen::Vector2d pan = Eigen::Vector2d::Zero();
  double zoom = 1.0;
  std::string simplifier_model;  // the .onnx the simplified drawing came from ("" for none)
  PaintOptions options;
  PaintingSettings painting;
  std::vector<Polyline2D> polylines;
  StrokeSet strokes;
};

// The mesh a project refers to, as found on disk.
enum class MeshStatus { Found, Changed, Missing };
struct MeshCheck {
  MeshStatus status = MeshStatus::Found;
  std::string warning;  // names the project, the mesh and both hashes; empty when Found
};

struct LoadedProject {
  Project project;  // mesh_path: the mesh found (the stored path when none was)
  std::vector<std::string> warnings;
  MeshCheck mesh;  // its warning is also in `warnings`
};

// `project_file` is where the text lives (or will): the mesh path is made relative to its folder.
std::string project_to_json(const Project& project, const std::filesystem::path& project_file);
Project project_from_json(const std::string& text, const std::filesystem::path& project_file);

void save_project(const std::filesystem::path& path, const Project& project);
// Parses, validates, and checks the mesh's hash.
LoadedProject load_project(const std::filesystem::path& path);
// Whether `mesh` is there and has `sha256` (a mesh the user located for `project_file`).
MeshCheck check_project_mesh(const std::filesystem::path& project_file,
                             const std::filesystem::path& mesh, const std::string& sha256);

}  // namespace suiboku
