// Extract, in the background (QtConcurrent with a QPromise): mesh → curvature → shaded view →
// rough lines → simplifier → silhouette → vectorization → strokes with the default picks, as
// core/pipeline/paint_pipeline.hpp's stages; progress per stage, cancel between stages. The UI
// thread only starts it and receives the Extraction (ui/document.hpp).
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <filesystem>
#include <optional>

#include "core/pipeline/paint_pipeline.hpp"
#include "core/view/camera.hpp"
#include "ui/document.hpp"

namespace suiboku::ui {

struct ExtractRequest {
  std::filesystem::path mesh_path;
  OrbitView view;
  Eigen::Vector2d pan = Eigen::Vector2d::Zero();  // ui/model_view.hpp
  double zoom = 1.0;
  int width = 1024, height = 1024;
  PaintOptions options;
  std::filesystem::path model_path;  // the simplifier (.onnx); unused for SimplifierMode::None
  PaintingSettings painting;
};

// Runs the whole extraction on the calling thread; `progress(percent, stage)` after each stage,
// and `cancelled()` polled between them (nullopt when it said yes). Throws Error.
std::optional<Extraction> run_extraction(const ExtractRequest& request,
                                         const std::function<void(int, const char*)>& progress,
                                         const std::function<bool()>& cancelled);

class ExtractJob : public QObject {
  Q_OBJECT

 public:
  explicit ExtractJob(QObject* parent = nullptr);
  ~ExtractJob() override;  // cancels and waits: the worker refers to this object
  void start(const ExtractRequest& request);
  void cancel();
  bool running() const { return watcher_.isRunning(); }

 signals:
  void progress(int percent, const QString& stage);
  void done(const std::shared_ptr<Extraction>& result);
  void failed(const QString& message);
  void cancelled();

 private:
  QFutureWatcher<std::shared_ptr<Extraction>> watcher_;
  QString error_;
};

}  // namespace suiboku::ui
