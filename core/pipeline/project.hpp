// The project file (.suiboku): one JSON document with a schema version that holds everything a
// painting needs to be reopened exactly — the mesh (path and SHA-256), the camera, every
// parameter of the pipeline (line thresholds, simplifier, μ, silhouette, default pick, the
// painter's scale — detail, fragment length, joining — thickness, style), the vectorizer's
// polylines and the edited strokes (each with its strength, "salience").
//
//   { "suiboku_project": 1, "mesh": {"path": "bunny.ply", "sha256": "…"}, "camera": {…},
//     "simplifier_model": "…/simplifier.onnx", "options": {…},
//     "painting": {"paper": {"width_mm", "height_mm", "margin_mm"}, "ink": {"c1", …}, "seed"},
//     "polylines": [{"closed": false, "points": [[x, y], …]}, …],
//     "strokes": {"next_id": 42, "items": [{"id", "points", "closed", "picked", "region",
//                 "origin", "t_min", "t_max", "style", "dipped_ratio", "dip_time_s"}, …]} }
//
// The mesh path is stored relative to the project file's folder when the mesh lies under it (so a
// folder can be moved whole), absolute otherwise. Loading validates every field: a missing field,
// a wrong type, a value out of range or a newer schema version is an Error naming the file and
// the field. A mesh whose SHA-256 changed (or that is missing) is a warning naming both hashes —
// the strokes are still the artist's work. Saving is atomic.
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
  std::string simplifier_model;  // the .onnx the simplified drawing came from ("" for none)
  PaintOptions options;
  PaintingSettings painting;
  std::vector<Polyline2D> polylines;
  StrokeSet strokes;
};

struct LoadedProject {
  Project project;
  std::vector<std::string> warnings;
};

// `project_file` is where the text lives (or will): the mesh path is made relative to its folder.
std::string project_to_json(const Project& project, const std::filesystem::path& project_file);
Project project_from_json(const std::string& text, const std::filesystem::path& project_file);

void save_project(const std::filesystem::path& path, const Project& project);
// Parses, validates, and checks the mesh's hash.
LoadedProject load_project(const std::filesystem::path& path);

}  // namespace suiboku
