// The UI thread's longest block: the longest gap between ticks of a 1 ms timer on it, from
// construction to worst_ms() (shared by the QtTests and the UI benchmarks).
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <algorithm>

namespace suiboku::test {

class UiBlockMeter {
 public:
  UiBlockMeter() {
    clock_.start();
    last_ = clock_.nsecsElapsed();
    tick_.setInterval(1);
    QObject::connect(&tick_, &QTimer::timeout, [this] {
      const qint64 now = clock_.nsecsElapsed();
      worst_ = std::max(worst_, now - last_);
      last_ = now;
    });
    tick_.start();
  }
  double worst_ms() const { return static_cast<double>(worst_) / 1e6; }

 private:
  QElapsedTimer clock_;
  QTimer tick_;
  qint64 last_ = 0, worst_ = 0;
};

}  // namespace suiboku::test
