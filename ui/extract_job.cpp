#include "ui/extract_job.hpp"

#include <QPromise>
#include <QtConcurrent>

#include "ui/failure_report.hpp"
#include "ui/job_watch.hpp"

namespace suiboku::ui {

ExtractJob::ExtractJob(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcherBase::progressValueChanged, this,
          [this](int v) { emit progress(v, watcher_.progressText()); });
  report_job_end(watcher_, error_, this, &ExtractJob::done);
}

ExtractJob::~ExtractJob() {
  stop_job(watcher_, this);
}

void ExtractJob::start(const ExtractRequest& request, std::shared_ptr<const ViewSession> session) {
  error_.clear();
  watcher_.setFuture(QtConcurrent::run(
      [this, request, session = std::move(session)](QPromise<std::shared_ptr<Extraction>>& p) {
        p.setProgressRange(0, 100);
        error_ = failure_of([&] {  // read on the UI thread after finished
          StageHooks hooks;
          hooks.progress = [&](int v, const char* what) {
            p.setProgressValueAndText(v, QString::fromUtf8(what));
          };
          hooks.cancelled = [&] { return p.isCanceled(); };
          auto e = session ? session->extract(request, hooks) : extract(request, hooks);
          if (e) p.addResult(std::make_shared<Extraction>(std::move(*e)));
        });
      }));
}

void ExtractJob::cancel() {
  watcher_.cancel();
}

}  // namespace suiboku::ui
