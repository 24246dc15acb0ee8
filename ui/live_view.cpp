#include "ui/live_view.hpp"
#include "ui/failure_report.hpp"

#include <QPromise>
#include <QtConcurrent>

#include "core/base/error.hpp"

namespace suiboku::ui {
namespace {

// The session with the model, or without it when the model does not load (the overlay needs
// none; a painting that asks for the neural simplifier then fails with the model's message).
// Throws Cancelled when `o.cancelled` says so.
std::shared_ptr<const ViewSession> build_session(const std::filesystem::path& path,
                                                 const std::shared_ptr<const Mesh>& mesh,
                                                 const std::filesystem::path& model,
                                                 const ViewSessionOptions& o) {
  std::shared_ptr<const ViewSession> with_model;
  if (failure_of([&] {
        with_model = std::make_shared<const ViewSession>(path, mesh, model, o);
      }).isEmpty())
    return with_model;
  return std::make_shared<const ViewSession>(path, mesh, std::filesystem::path(), o);
}

}  // namespace

LiveView::LiveView(QObject* parent) : QObject(parent) {
  overlay_pool_.setMaxThreadCount(1);
  work_pool_.setMaxThreadCount(1);
  connect(&building_, &QFutureWatcherBase::finished, this, [this] {
    const auto f = building_.future();
    if (session_pending_) {
      start_session();  // a newer mesh came while this one was built
      return;
    }
    // No result: the file could not be read (Extract tells why); another mesh: cleared since.
    if (f.resultCount() == 0 || f.result()->mesh() != mesh_) return;
    session_ = f.result();
    emit session_ready();
  });
  connect(&overlay_, &QFutureWatcherBase::finished, this, [this] {
    overlay_in_flight_ = false;
    const auto f = overlay_.future();
    if (f.resultCount() > 0) emit overlay_ready(f.result(), overlay_camera_);
    if (pending_overlay_) start_overlay();
  });
  connect(&painting_, &QFutureWatcherBase::finished, this, [this] {
    const auto f = painting_.future();
    const bool latest = running_painting_ == painting_generation_.load();
    if (pending_painting_) {
      start_painting();
    } else if (latest && f.resultCount() > 0) {
      emit painting_ready(f.result());
    } else if (latest && !painting_error_.isEmpty()) {
      emit painting_failed(painting_error_);
    }
  });
}

LiveView::~LiveView() {
  for (QFutureWatcherBase* w :
       std::initializer_list<QFutureWatcherBase*>{&building_, &overlay_, &painting_})
    w->disconnect(this);
  ++painting_generation_;  // a painting stops at its next stage
  building_.cancel();      // the session's build at its next step
  overlay_pool_.waitForDone();
  work_pool_.waitForDone();
}

void LiveView::set_mesh(const std::filesystem::path& path, std::shared_ptr<const Mesh> mesh,
                        const std::filesystem::path& model) {
  session_.reset();
  cancel_painting();
  path_ = path;
  mesh_ = std::move(mesh);
  model_ = model;
  if (!mesh_) {
    building_.cancel();
    return;
  }
  if (building_.isRunning()) {
    session_pending_ = true;
    building_.cancel();  // the mesh before is no longer wanted
    return;
  }
  start_session();
}

void LiveView::clear() {
  set_mesh({}, nullptr, {});
}

void LiveView::start_session() {
  session_pending_ = false;
  building_.setFuture(QtConcurrent::run(
      &work_pool_, [path = path_, mesh = mesh_,
                    model = model_](QPromise<std::shared_ptr<const ViewSession>>& p) {
        ViewSessionOptions o;
        o.cancelled = [&p] { return p.isCanceled(); };
        // No session when cancelled (the window closes, another mesh came) or when the mesh
        // file cannot be hashed: Extract then reads the file and says why.
        failure_of([&] { p.addResult(build_session(path, mesh, model, o)); });
      }));
}

void LiveView::request_overlay(const Camera& camera, const LineOptions& options) {
  if (!session_) return;
  pending_overlay_ = OverlayRequest{camera, options};
  if (!overlay_in_flight_) start_overlay();
}

void LiveView::start_overlay() {
  const OverlayRequest r = *std::exchange(pending_overlay_, std::nullopt);
  overlay_camera_ = r.camera;
  overlay_in_flight_ = true;
  overlay_.setFuture(QtConcurrent::run(&overlay_pool_, [session = session_, r] {
    return std::make_shared<const LineSet>(session->visible_lines(r.camera, r.options));
  }));
}

void LiveView::request_painting(const ExtractRequest& request) {
  if (!session_) return;
  pending_painting_ = request;
  ++painting_generation_;  // the running one, if any, stops at its next stage
  if (!painting_.isRunning()) start_painting();
}

void LiveView::cancel_painting() {
  pending_painting_.reset();
  ++painting_generation_;
}

void LiveView::start_painting() {
  const ExtractRequest r = *std::exchange(pending_painting_, std::nullopt);
  running_painting_ = painting_generation_.load();
  painting_error_.clear();
  painting_.setFuture(QtConcurrent::run(
      &work_pool_, [this, session = session_, r,
                    generation = running_painting_](QPromise<std::shared_ptr<const Project>>& p) {
        StageHooks hooks;
        hooks.cancelled = [this, generation] { return generation != painting_generation_.load(); };
        painting_error_ = failure_of([&] {  // read after finished
          if (auto painted = session->painting(r, kPreviewPx, hooks))
            p.addResult(std::make_shared<const Project>(std::move(*painted)));
        });
      }));
}

}  // namespace suiboku::ui
