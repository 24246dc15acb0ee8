// A warm view session: one loaded mesh with what every view of it shares, kept while
// the user orbits, so choosing the viewpoint is live. It holds the mesh, its curvature (computed
// once), the mesh file's SHA-256, and two loaded simplifiers kept warm — one for the pause
// preview's size, one for Extract's (OpenCV re-allocates a net's buffers when the input size
// changes, so each size keeps its own net). A cv::dnn::Net runs one forward at a time: each net
// is used under its own mutex. Thread-safe: the three operations may run at once on workers.
//
//   visible_lines  the camera's visible line drawing (OC, SC, AR, boundaries, creases; hidden
//                  pieces dropped) for the model view's overlay; no simplifier
//   painting       the automatically selected painting of a view at `size` px (its longer side):
//                  the paint() stages (core/pipeline/paint_pipeline.hpp) on the camera scaled to
//                  that size, the pixel lengths of the options scaled with it; a Project without
//                  layers, never the document's
//   extract        Extract at the request's size: the same Extraction extract()
//                  (core/pipeline/extraction.hpp) gives for the same mesh file and view, without
//                  re-reading the file or recomputing the curvature. When the file's bytes no
//                  longer match the session's SHA-256 it is extract() itself (the file re-read).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/pipeline/extraction.hpp"

namespace suiboku {

// The sizes the two nets are warmed at (one blank forward each when the session is built, so the
// first preview and the first Extract do not pay OpenCV's allocation); 0: not warmed.
struct ViewSessionOptions {
  int preview_px = 512;
  int extract_px = 1024;
  // Polled between the steps of building the session (the hash, the curvature, each net's load
  // and warm-up); true throws Cancelled (core/io/isolated_call.hpp), so a window that closes does
  // not wait for the rest.
  std::function<bool()> cancelled;
};

class ViewSession {
 public:
  // Computes the curvature and the file's SHA-256 and loads the model (twice) when `model` is
  // not empty. Throws Error naming the file when the mesh file or the model cannot be read.
  ViewSession(std::filesystem::path mesh_path, std::shared_ptr<const Mesh> mesh,
              const std::filesystem::path& model, const ViewSessionOptions& options = {});
  ~ViewSession();
  ViewSession(const ViewSession&) = delete;
  ViewSession& operator=(const ViewSession&) = delete;

  const std::filesystem::path& mesh_path() const { return mesh_path_; }
  const std::shared_ptr<const Mesh>& mesh() const { return mesh_; }
  bool has_model() const { return extract_net_ != nullptr; }

  LineSet visible_lines(const Camera& camera, const LineOptions& options) const;
  // Throws Error when the options ask for the neural simplifier and the session has no model.
  std::optional<Project> painting(const ExtractRequest& request, int size,
                                  const StageHooks& hooks = {}) const;
  // Throws Error as extract() does; also when the request names another mesh file. A request for
  // another model than the session's is extract() itself.
  std::optional<Extraction> extract(const ExtractRequest& request,
                                    const StageHooks& hooks = {}) const;

 private:
  struct Net;
  const Simplifier* net_for(const PaintOptions& options, const Net* net) const;

  std::filesystem::path mesh_path_, model_path_;
  std::shared_ptr<const Mesh> mesh_;
  Curvature curvature_;
  std::string sha256_;
  std::unique_ptr<Net> preview_net_, extract_net_;
  mutable std::mutex workspace_mutex_;
  mutable LineWorkspace workspace_;  // the overlay's scratch, used by one view at a time
};

// The options of a painting drawn at `scale` times the image size: lengths in pixels scaled.
PaintOptions scaled_paint_options(const PaintOptions& options, float scale);

}  // namespace suiboku
