#include "ui/mesh_job.hpp"
#include "ui/failure_report.hpp"

#include <QPromise>
#include <QtConcurrent>

#include "core/io/isolated_call.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/view/shading.hpp"
#include "ui/job_watch.hpp"

namespace suiboku::ui {

MeshJob::MeshJob(QObject* parent) : QObject(parent) {
  report_job_end(watcher_, error_, this, &MeshJob::loaded);
}

MeshJob::~MeshJob() {
  stop_job(watcher_, this);
}

void MeshJob::start(const std::filesystem::path& mesh, const Camera& camera) {
  cancel();
  watcher_.waitForFinished();  // within 50 ms of the cancel (mesh_io.hpp)
  error_.clear();
  watcher_.setFuture(
      QtConcurrent::run([this, mesh, camera](QPromise<std::shared_ptr<LoadedMesh>>& p) {
        const QString failed = failure_of([&] {
          MeshLoadOptions load;
          load.cancelled = [&] { return p.isCanceled(); };
          auto out = std::make_shared<LoadedMesh>();
          out->mesh = std::make_shared<const Mesh>(load_mesh(mesh, nullptr, load));
          if (p.isCanceled()) return;
          out->shaded = render_shaded(*out->mesh, camera);
          p.addResult(std::move(out));
        });
        // Read on the UI thread after finished; a cancel (the load throws Cancelled only then)
        // is the watcher's to report.
        if (!p.isCanceled()) error_ = failed;
      }));
}

void MeshJob::cancel() {
  watcher_.cancel();
}

}  // namespace suiboku::ui
