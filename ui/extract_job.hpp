// Extract, in the background (QtConcurrent with a QPromise): core's extract()
// (core/pipeline/extraction.hpp) on a worker thread, its stage hooks turned into the promise's
// progress and cancel. The UI thread only starts it and receives the Extraction.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <memory>

#include "core/pipeline/extraction.hpp"

namespace suiboku::ui {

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
