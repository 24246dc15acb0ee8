#include "ui/extract_job.hpp"

#include <QPromise>
#include <QtConcurrent>

#include "core/base/error.hpp"
#include "core/io/file_hash.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/view/shading.hpp"
#include "core/view/silhouette.hpp"
#include "ui/model_view.hpp"

namespace suiboku::ui {

std::optional<Extraction> run_extraction(const ExtractRequest& r,
                                         const std::function<void(int, const char*)>& progress,
                                         const std::function<bool()>& cancelled) {
  const auto stage = [&](int percent, const char* what) {
    if (progress) progress(percent, what);
    return !(cancelled && cancelled());
  };
  std::unique_ptr<Simplifier> simplifier;
  if (r.options.simplifier == SimplifierMode::Neural)
    simplifier = std::make_unique<Simplifier>(r.model_path);  // fails fast, never a fallback
  if (!stage(2, "loading the mesh")) return std::nullopt;
  // The reader runs in a child process that Cancel (and window close) kills within 50 ms.
  MeshLoadOptions load;
  load.cancelled = cancelled;
  std::shared_ptr<const Mesh> shared_mesh;
  try {
    shared_mesh = std::make_shared<const Mesh>(load_mesh(r.mesh_path, nullptr, load));
  } catch (const Cancelled&) {
    return std::nullopt;
  }
  const Mesh& mesh = *shared_mesh;
  if (!stage(10, "curvature")) return std::nullopt;
  const Curvature curv = compute_curvature(mesh);
  const Camera camera = view_camera(mesh, r.view, r.pan, r.zoom, r.width, r.height);
  Extraction e;
  e.layers.mesh = shared_mesh;
  if (!stage(30, "shading")) return std::nullopt;
  e.layers.shaded = render_shaded(mesh, camera);
  if (!stage(40, "lines")) return std::nullopt;
  e.layers.rough = rough_drawing(mesh, curv, camera, r.options.lines);
  if (!stage(60, "simplifier")) return std::nullopt;
  e.layers.simplified = simplified_drawing(e.layers.rough, r.options, simplifier.get());
  if (!stage(80, "silhouette")) return std::nullopt;
  e.layers.mask = silhouette_mask(mesh, camera);
  if (!stage(85, "vectorization")) return std::nullopt;
  auto vec = std::make_shared<Vectorization>(e.layers.simplified, r.options.vectorize);
  Project& p = e.project;
  p.polylines = vec->split(r.options.vectorize.mu);
  const std::vector<Region> regions =
      classify_regions(p.polylines, e.layers.mask, r.options.silhouette);
  p.strokes =
      make_strokes(p.polylines, regions, r.options.pick, r.options.thickness, r.options.style);
  p.mesh_path = r.mesh_path;
  p.mesh_sha256 = sha256_file(r.mesh_path);
  p.camera = camera;
  p.orbit = r.view;
  p.simplifier_model = simplifier ? r.model_path.string() : "";
  p.options = r.options;
  p.painting = r.painting;
  e.vectorization = std::move(vec);
  stage(100, "done");
  return e;
}

ExtractJob::ExtractJob(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcherBase::progressValueChanged, this,
          [this](int v) { emit progress(v, watcher_.progressText()); });
  connect(&watcher_, &QFutureWatcherBase::finished, this, [this] {
    if (watcher_.isCanceled() || watcher_.future().resultCount() == 0) {
      if (!error_.isEmpty())
        emit failed(error_);
      else
        emit cancelled();
      return;
    }
    emit done(watcher_.result());
  });
}

ExtractJob::~ExtractJob() {
  watcher_.disconnect(this);
  watcher_.cancel();
  watcher_.waitForFinished();
}

void ExtractJob::start(const ExtractRequest& request) {
  error_.clear();
  watcher_.setFuture(QtConcurrent::run([this, request](QPromise<std::shared_ptr<Extraction>>& p) {
    p.setProgressRange(0, 100);
    try {
      auto e = run_extraction(
          request,
          [&](int v, const char* what) { p.setProgressValueAndText(v, QString::fromUtf8(what)); },
          [&] { return p.isCanceled(); });
      if (e) p.addResult(std::make_shared<Extraction>(std::move(*e)));
    } catch (const std::exception& ex) {
      error_ = QString::fromStdString(ex.what());  // read on the UI thread after finished
    }
  }));
}

void ExtractJob::cancel() {
  watcher_.cancel();
}

}  // namespace suiboku::ui
