#include "core/pipeline/view_session.hpp"

#include <algorithm>

#include "core/base/error.hpp"
#include "core/io/file_hash.hpp"
#include "core/io/isolated_call.hpp"
#include "core/lines/visibility.hpp"
#include "core/view/depth_buffer.hpp"

namespace suiboku {

struct ViewSession::Net {
  explicit Net(const std::filesystem::path& model) : simplifier(model) {}
  Simplifier simplifier;
  std::mutex mutex;  // one forward at a time (cv::dnn::Net is not reentrant)
};

namespace {

void warm(const Simplifier& simplifier, int px) {
  if (px > 0) simplifier.run(cv::Mat(px, px, CV_8UC1, cv::Scalar(255)));
}

}  // namespace

ViewSession::ViewSession(std::filesystem::path mesh_path, std::shared_ptr<const Mesh> mesh,
                         const std::filesystem::path& model, const ViewSessionOptions& options)
    : mesh_path_(std::move(mesh_path)), model_path_(model), mesh_(std::move(mesh)) {
  if (!mesh_) throw Error("a view session needs a loaded mesh");
  const auto step = [&] {
    if (options.cancelled && options.cancelled()) throw Cancelled();
  };
  sha256_ = sha256_file(mesh_path_);
  step();
  curvature_ = compute_curvature(*mesh_);
  if (model.empty()) return;
  step();
  preview_net_ = std::make_unique<Net>(model);
  step();
  extract_net_ = std::make_unique<Net>(model);
  step();
  warm(preview_net_->simplifier, options.preview_px);
  step();
  warm(extract_net_->simplifier, options.extract_px);
}

ViewSession::~ViewSession() = default;

LineSet ViewSession::visible_lines(const Camera& camera, const LineOptions& options) const {
  std::unique_lock lock(workspace_mutex_, std::try_to_lock);
  LineWorkspace fresh;  // another view is using the session's scratch: this one brings its own
  LineSet lines =
      extract_lines(*mesh_, curvature_, camera, options, lock.owns_lock() ? workspace_ : fresh);
  lock = {};
  VisibilityOptions visibility;
  visibility.keep_hidden = false;
  return remove_hidden_lines(lines, camera, rasterize_depth(*mesh_, camera), visibility);
}

PaintOptions scaled_paint_options(const PaintOptions& options, float scale) {
  PaintOptions o = options;
  o.vectorize.min_length_px *= scale;
  for (JoinOptions* j : {&o.outline_join, &o.inner_join}) {
    j->max_gap_px *= scale;
    j->tangent_px *= scale;
  }
  return o;
}

const Simplifier* ViewSession::net_for(const PaintOptions& options, const Net* net) const {
  if (options.simplifier == SimplifierMode::None) return nullptr;
  if (!net) throw Error("the neural simplifier was asked for but the session has no model");
  return &net->simplifier;
}

std::optional<Project> ViewSession::painting(const ExtractRequest& r, int size,
                                             const StageHooks& hooks) const {
  const ViewChoice view = resolve_view(*mesh_, r.view);
  const double scale = size / static_cast<double>(std::max(view.camera.width, view.camera.height));
  const Camera camera = scaled_camera(view.camera, scale);
  PaintOptions options = scaled_paint_options(r.options, static_cast<float>(scale));
  options.paper = r.painting.paper;
  const Simplifier* simplifier = net_for(options, preview_net_.get());
  std::unique_lock<std::mutex> lock;
  if (simplifier) lock = std::unique_lock(preview_net_->mutex);
  std::optional<PaintResult> painted =
      paint(*mesh_, curvature_, camera, options, simplifier, hooks);
  if (!painted) return std::nullopt;
  Project p;
  p.mesh_path = mesh_path_;
  p.mesh_sha256 = sha256_;
  p.camera = camera;
  p.orbit = view.orbit;
  p.options = options;
  p.painting = r.painting;
  p.polylines = std::move(painted->polylines);
  p.strokes = std::move(painted->strokes);
  return p;
}

std::optional<Extraction> ViewSession::extract(const ExtractRequest& r,
                                               const StageHooks& hooks) const {
  if (r.mesh_path != mesh_path_)
    throw Error("the view session holds " + mesh_path_.string() + ", not " + r.mesh_path.string());
  if (!hooks.next(2, "checking the mesh")) return std::nullopt;
  const bool neural = r.options.simplifier == SimplifierMode::Neural;
  // The file changed on disk, or another model: what extract() would read is not the session's.
  if (sha256_file(mesh_path_) != sha256_ ||
      (neural && (!extract_net_ || r.model_path != model_path_)))
    return suiboku::extract(r, hooks);
  ExtractInputs in;
  in.mesh = mesh_;
  in.curvature = &curvature_;
  in.simplifier = net_for(r.options, extract_net_.get());
  in.mesh_sha256 = sha256_;
  std::unique_lock<std::mutex> lock;
  if (in.simplifier) lock = std::unique_lock(extract_net_->mutex);
  return extract_loaded(r, in, hooks);
}

}  // namespace suiboku
