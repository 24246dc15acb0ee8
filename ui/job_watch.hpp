// What the background jobs share (ui/extract_job.hpp, ui/mesh_job.hpp): a Qt Concurrent worker
// whose end is one of three signals of its job — the result, the message of what the worker
// threw (kept by the worker, read on the UI thread once it has finished), or a cancel.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>

namespace suiboku::ui {

// Connects the watcher's end to `job`: (job->*done)(result) when there is a result, else
// job->failed(error) when the worker left a message in `error`, else job->cancelled().
template <typename T, typename Job>
void report_job_end(QFutureWatcher<T>& watcher, const QString& error, Job* job,
                    void (Job::*done)(const T&)) {
  QObject::connect(&watcher, &QFutureWatcherBase::finished, job, [&watcher, &error, job, done] {
    if (watcher.isCanceled() || watcher.future().resultCount() == 0) {
      if (!error.isEmpty())
        emit job->failed(error);
      else
        emit job->cancelled();
      return;
    }
    (job->*done)(watcher.result());  // the job's result signal
  });
}

// For a job's destructor: the worker refers to the job, so it is told nothing more, cancelled and
// waited for.
template <typename T>
void stop_job(QFutureWatcher<T>& watcher, const QObject* job) {
  watcher.disconnect(job);
  watcher.cancel();
  watcher.waitForFinished();
}

}  // namespace suiboku::ui
