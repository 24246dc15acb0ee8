// Extract: the one sequence from a mesh file and a view to a Project that both faces run — the
// CLI's `paint` and the GUI's Extract (docs/design.md, "The pipeline"). mesh → curvature → the
// view's camera → (shaded view) → the paint stages of core/pipeline/paint_pipeline.hpp → a Project
// with every parameter, its layers and the Vectorization that re-splits it at a new μ
// (core/pipeline/resplit.hpp).
//
// Progress: StageHooks::next(percent, stage) before each stage; a cancel asked for between two
// stages, or while the mesh is read, ends the run with nullopt and nothing else. The mesh file is
// checked first and read in a child process while the simplifier loads, so a bad model fails
// before the long stages (and before the first progress call); SimplifierMode::Neural never falls
// back to None.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/pipeline/paint_pipeline.hpp"
#include "core/pipeline/project.hpp"
#include "core/pipeline/view_camera.hpp"

namespace suiboku {

struct ExtractRequest {
  std::filesystem::path mesh_path;
  ViewRequest view;
  PaintOptions options;
  std::filesystem::path model_path;  // the simplifier (.onnx); unused for SimplifierMode::None
  PaintingSettings painting;
  bool shade = true;  // render the shaded view (the GUI's layer; the CLI has no use for it)
};

// What the editor shows beside the strokes: CV_8UC1 images at the camera's size (the shaded model,
// the rough and simplified drawings, the silhouette mask), empty when not extracted.
struct ExtractionLayers {
  cv::Mat shaded, rough, simplified, mask;
  std::shared_ptr<const Mesh> mesh;  // the extracted mesh
};

struct Extraction {
  Project project;  // mesh (path, SHA-256), camera, orbit, options, painting, polylines, strokes
  ExtractionLayers layers;
  std::shared_ptr<const Vectorization> vectorization;
  std::vector<Region> regions;  // one per project.polylines
};

// Throws Error (the mesh, the model, the view) naming the file.
std::optional<Extraction> extract(const ExtractRequest& request, const StageHooks& hooks = {});

// What extract() reads and computes before the view: the loaded mesh, its curvature, the loaded
// simplifier (null for SimplifierMode::None) and the SHA-256 of request.mesh_path's bytes. A warm
// session (core/pipeline/view_session.hpp) hands in its own; extract() is this after loading.
struct ExtractInputs {
  std::shared_ptr<const Mesh> mesh;
  const Curvature* curvature = nullptr;
  const Simplifier* simplifier = nullptr;
  std::string mesh_sha256;
};
// The same Extraction as extract() gives for the same mesh, from the stage after the curvature.
std::optional<Extraction> extract_loaded(const ExtractRequest& request, const ExtractInputs& loaded,
                                         const StageHooks& hooks = {});

}  // namespace suiboku
