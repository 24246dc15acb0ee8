#include "core/pipeline/extraction.hpp"

#include "core/io/file_hash.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/view/shading.hpp"

namespace suiboku {
namespace {

Project project_of(const ExtractRequest& r, const ViewChoice& view, PaintResult&& painted,
                   bool with_model, const std::string& mesh_sha256) {
  Project p;
  p.mesh_path = r.mesh_path;
  p.mesh_sha256 = mesh_sha256;
  p.camera = view.camera;
  p.orbit = view.orbit;
  if (!r.view.camera) {  // a fixed camera takes no pan or zoom (view_camera.hpp)
    p.pan = r.view.pan;
    p.zoom = r.view.zoom;
  }
  p.simplifier_model = with_model ? r.model_path.string() : "";
  p.options = r.options;
  p.options.paper = r.painting.paper;
  p.painting = r.painting;
  p.polylines = std::move(painted.polylines);
  p.strokes = std::move(painted.strokes);
  return p;
}

}  // namespace

std::optional<Extraction> extract(const ExtractRequest& r, const StageHooks& hooks) {
  // The reader's child process reads the mesh while this thread loads the simplifier. A cancel
  // kills the reader within 50 ms (mesh_io.hpp); so does a bad model (`reading`'s destructor).
  MeshLoadOptions load;
  load.cancelled = hooks.cancelled;
  PendingMesh reading(r.mesh_path, load);
  std::unique_ptr<Simplifier> simplifier;
  if (r.options.simplifier == SimplifierMode::Neural)
    simplifier = std::make_unique<Simplifier>(r.model_path);  // fails fast, never a fallback
  ExtractInputs loaded;
  loaded.mesh_sha256 = sha256_bytes(reading.bytes());
  if (!hooks.next(2, "loading the mesh")) return std::nullopt;
  try {
    loaded.mesh = std::make_shared<const Mesh>(reading.mesh());
  } catch (const Cancelled&) {
    return std::nullopt;
  }
  if (!hooks.next(10, "curvature")) return std::nullopt;
  const Curvature curv = compute_curvature(*loaded.mesh);
  loaded.curvature = &curv;
  loaded.simplifier = simplifier.get();
  return extract_loaded(r, loaded, hooks);
}

std::optional<Extraction> extract_loaded(const ExtractRequest& r, const ExtractInputs& loaded,
                                         const StageHooks& hooks) {
  const Mesh& mesh = *loaded.mesh;
  const ViewChoice view = resolve_view(mesh, r.view);
  Extraction e;
  if (r.shade) {
    if (!hooks.next(30, "shading")) return std::nullopt;
    e.layers.shaded = render_shaded(mesh, view.camera);
  }
  PaintOptions options = r.options;
  options.paper = r.painting.paper;  // strokes are measured on the painting's own sheet
  std::optional<PaintResult> painted =
      paint(mesh, *loaded.curvature, view.camera, options, loaded.simplifier, hooks);
  if (!painted) return std::nullopt;
  e.layers.rough = std::move(painted->rough);
  e.layers.simplified = std::move(painted->simplified);
  e.layers.mask = std::move(painted->mask);
  e.layers.mesh = loaded.mesh;
  e.vectorization = std::move(painted->vectorization);
  e.regions = std::move(painted->regions);
  const bool with_model = r.options.simplifier == SimplifierMode::Neural;
  e.project = project_of(r, view, std::move(*painted), with_model, loaded.mesh_sha256);
  hooks.next(100, "done");
  return e;
}

}  // namespace suiboku
