// The UI thread's longest block: the longest gap between ticks of a 1 ms timer on it, from
// construction to worst_ms() (shared by the QtTests and the UI benchmarks). worst_cpu_ms() is the
// UI thread's own CPU time within its longest-working gap: the work it did without returning to
// the event loop, which other processes on a loaded machine (a CI run beside fuzzers) cannot
// lengthen the way they lengthen the wall-clock gap by taking its core.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <algorithm>
#include <ctime>

namespace suiboku::test {

class UiBlockMeter {
 public:
  UiBlockMeter() {
    clock_.start();
    last_ = clock_.nsecsElapsed();
    last_cpu_ = thread_cpu_ns();
    tick_.setInterval(1);
    QObject::connect(&tick_, &QTimer::timeout, [this] {
      const qint64 now = clock_.nsecsElapsed(), cpu = thread_cpu_ns();
      worst_ = std::max(worst_, now - last_);
      worst_cpu_ = std::max(worst_cpu_, cpu - last_cpu_);
      last_ = now;
      last_cpu_ = cpu;
    });
    tick_.start();
  }
  double worst_ms() const { return static_cast<double>(worst_) / 1e6; }
  double worst_cpu_ms() const { return static_cast<double>(worst_cpu_) / 1e6; }

 private:
  static qint64 thread_cpu_ns() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<qint64>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
  }
  QElapsedTimer clock_;
  QTimer tick_;
  qint64 last_ = 0, worst_ = 0, last_cpu_ = 0, worst_cpu_ = 0;
};

}  // namespace suiboku::test
