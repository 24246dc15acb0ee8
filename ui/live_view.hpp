// Choosing the viewpoint live: the warm view session (core/pipeline/view_session.hpp)
// of the mesh the window shows, built in the background, and the two things it computes while
// the user orbits — the model view's line overlay and, after a pause, the automatically selected
// painting of the view at 512² — on worker threads, never the UI thread. Latest wins: each
// request gets a generation; a job runs at a time per kind and a request that comes while it
// runs waits as the one pending request (a newer one replaces it); a painting whose view is no
// longer the latest stops at its next stage, and only the latest painting is delivered. The
// overlay's result is shown even when a newer view is pending (it is at most one step behind).
// The overlay has its own worker thread, so a painting or the session being built never delays
// it. Nothing here touches the document.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>
#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>

#include "core/pipeline/view_session.hpp"

namespace suiboku::ui {

class LiveView : public QObject {
  Q_OBJECT

 public:
  static constexpr int kPreviewPx = 512;

  explicit LiveView(QObject* parent = nullptr);
  ~LiveView() override;  // cancels and waits: the workers refer to this object

  // Builds the session over `mesh` (read from `path`) in the background, with the simplifier
  // `model` when it loads (without it otherwise: the overlay still works). The session before is
  // dropped at once.
  void set_mesh(const std::filesystem::path& path, std::shared_ptr<const Mesh> mesh,
                const std::filesystem::path& model);
  void clear();
  // The session, once built for the latest mesh; null before.
  std::shared_ptr<const ViewSession> session() const { return session_; }
  const Mesh* mesh() const { return mesh_.get(); }

  void request_overlay(const Camera& camera, const LineOptions& options);
  void request_painting(const ExtractRequest& request);
  // Any painting running or pending is dropped (the document changed; Extract started).
  void cancel_painting();
  // Until its result is delivered on the UI thread (the worker may be done before that), or while
  // a newer view waits.
  bool overlay_busy() const { return overlay_in_flight_ || pending_overlay_.has_value(); }
  bool painting_busy() const { return painting_.isRunning() || pending_painting_.has_value(); }

 signals:
  void session_ready();
  void overlay_ready(const std::shared_ptr<const LineSet>& lines, const Camera& camera);
  void painting_ready(const std::shared_ptr<const Project>& painting);
  void painting_failed(const QString& message);

 private:
  struct OverlayRequest {
    Camera camera;
    LineOptions options;
  };
  void start_session();
  void start_overlay();
  void start_painting();

  QThreadPool overlay_pool_, work_pool_;  // one thread each
  std::shared_ptr<const ViewSession> session_;
  std::shared_ptr<const Mesh> mesh_;  // the latest mesh asked for
  std::filesystem::path path_, model_;
  bool session_pending_ = false;
  QFutureWatcher<std::shared_ptr<const ViewSession>> building_;
  std::optional<OverlayRequest> pending_overlay_;
  bool overlay_in_flight_ = false;
  Camera overlay_camera_;
  QFutureWatcher<std::shared_ptr<const LineSet>> overlay_;
  std::optional<ExtractRequest> pending_painting_;
  std::atomic<int> painting_generation_{0};
  int running_painting_ = 0;
  QFutureWatcher<std::shared_ptr<const Project>> painting_;
  QString painting_error_;
};

}  // namespace suiboku::ui
