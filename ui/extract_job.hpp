// Extract, in the background (QtConcurrent with a QPromise): core's extract()
// (core/pipeline/extraction.hpp) on a worker thread, its stage hooks turned into the promise's
// progress and cancel. The UI thread only starts it and receives the Extraction. With a warm view
// session of the request's mesh (core/pipeline/view_session.hpp) it is the session's extract:
// the same Extraction without re-reading the file, recomputing the curvature or loading the net.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <memory>

#include "core/pipeline/extraction.hpp"
#include "core/pipeline/view_session.hpp"

namespace suiboku::ui {

class ExtractJob : public QObject {
  Q_OBJECT

 public:
  explicit ExtractJob(QObject* parent = nullptr);
  ~ExtractJob() override;  // cancels and waits: the worker refers to this object
  void start(const ExtractRequest& request, std::shared_ptr<const ViewSession> session = nullptr);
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
