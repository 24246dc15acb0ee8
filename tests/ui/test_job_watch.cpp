// The background jobs' shared end (ui/job_watch.hpp): a result is the job's result signal, a
// worker's message is `failed`, a cancel is `cancelled`; a job stopped in its destructor waits
// for its worker and reports nothing.
#include <QPromise>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <QtConcurrent>

#include "ui/job_watch.hpp"

using namespace suiboku::ui;

// A job of the shape ExtractJob and MeshJob have: its worker returns `value`, or fails with
// `message`, or waits until cancelled.
class NumberJob : public QObject {
  Q_OBJECT

 public:
  NumberJob() { report_job_end(watcher_, error_, this, &NumberJob::done); }
  ~NumberJob() override { stop_job(watcher_, this); }
  void start(int value, QString message = {}, bool wait_for_cancel = false) {
    error_.clear();
    watcher_.setFuture(QtConcurrent::run([=, this](QPromise<int>& p) {
      while (wait_for_cancel && !p.isCanceled()) QThread::msleep(1);
      if (p.isCanceled()) return;
      if (!message.isEmpty()) {
        error_ = message;
        return;
      }
      p.addResult(value);
    }));
  }
  void cancel() { watcher_.cancel(); }
  bool running() const { return watcher_.isRunning(); }

 signals:
  void done(const int& value);
  void failed(const QString& message);
  void cancelled();

 private:
  QFutureWatcher<int> watcher_;
  QString error_;
};

class JobWatchTest : public QObject {
  Q_OBJECT

 private slots:
  void aResultIsTheResultSignal() {
    NumberJob job;
    QSignalSpy done(&job, &NumberJob::done), failed(&job, &NumberJob::failed),
        cancelled(&job, &NumberJob::cancelled);
    job.start(42);
    QVERIFY(done.wait(10000));
    QCOMPARE(done.takeFirst().at(0).toInt(), 42);
    QCOMPARE(failed.count(), 0);
    QCOMPARE(cancelled.count(), 0);
  }

  void theWorkersMessageIsFailed() {
    NumberJob job;
    QSignalSpy done(&job, &NumberJob::done), failed(&job, &NumberJob::failed);
    job.start(1, "bunny.ply: not a mesh");
    QVERIFY(failed.wait(10000));
    QCOMPARE(failed.takeFirst().at(0).toString(), QString("bunny.ply: not a mesh"));
    QCOMPARE(done.count(), 0);
  }

  void aCancelIsCancelled() {
    NumberJob job;
    QSignalSpy done(&job, &NumberJob::done), cancelled(&job, &NumberJob::cancelled);
    job.start(7, {}, true);
    QTRY_VERIFY(job.running());
    job.cancel();
    QVERIFY(cancelled.wait(10000));
    QCOMPARE(done.count(), 0);
  }

  void aJobStoppedInItsDestructorWaitsAndSaysNothing() {
    auto job = std::make_unique<NumberJob>();
    QSignalSpy done(job.get(), &NumberJob::done), cancelled(job.get(), &NumberJob::cancelled);
    job->start(7, {}, true);
    QTRY_VERIFY(job->running());
    job.reset();  // cancels the waiting worker and returns once it has stopped
    QTest::qWait(50);
    QCOMPARE(done.count(), 0);
    QCOMPARE(cancelled.count(), 0);
  }
};

QTEST_MAIN(JobWatchTest)
#include "test_job_watch.moc"
