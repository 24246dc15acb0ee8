// The mesh of a reopened project, loaded in the background (QtConcurrent with a QPromise): core's
// load_mesh (core/mesh/mesh_io.hpp — the reader in a child process that Cancel kills within
// 50 ms) and the shaded view at the project's camera (core/view/shading.hpp), so the model view
// and the canvas's "Shaded model" layer show the original model. The UI thread only starts it
// and receives the result; Cancel (or the window closing) ends it within a second.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>

#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"

namespace suiboku::ui {

struct LoadedMesh {
  std::shared_ptr<const Mesh> mesh;
  cv::Mat shaded;  // CV_8UC1 at the camera's size
};

class MeshJob : public QObject {
  Q_OBJECT

 public:
  explicit MeshJob(QObject* parent = nullptr);
  ~MeshJob() override;  // cancels and waits: the worker refers to this object
  void start(const std::filesystem::path& mesh, const Camera& camera);
  void cancel();
  bool running() const { return watcher_.isRunning(); }

 signals:
  void loaded(const std::shared_ptr<LoadedMesh>& result);
  void failed(const QString& message);
  void cancelled();

 private:
  QFutureWatcher<std::shared_ptr<LoadedMesh>> watcher_;
  QString error_;
};

}  // namespace suiboku::ui
