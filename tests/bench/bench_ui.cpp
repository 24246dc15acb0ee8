// Responsiveness of the desktop application on the bunny (offscreen platform, real widgets):
//   BM_SliderToPreview        a width-slider step → the edit → the ink preview re-rendered and
//                             repainted (synchronously), per step
//   BM_UiBlockDuringExtract   the longest the UI thread went without serving a 1 ms timer while
//                             Extract ran in the background (one extraction per iteration)
//   BM_UiBlockDuringDrawing   the same while the robot panel drew the bunny on dobot-sim
//                             (time scale 40)
// The "max_block_ms" counters are the instrumented event-loop latency.
#include <benchmark/benchmark.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QSlider>
#include <QTimer>

#include "ui/main_window.hpp"

using namespace suiboku::ui;

namespace {

MainWindow& bunny_window() {
  static MainWindow* w = [] {
    auto* win = new MainWindow;
    win->resize(1500, 900);
    win->show();
    QSignalSpy done(win->extract_job(), &ExtractJob::done);
    win->open_path(SUIBOKU_MODELS_DIR "/bunny.ply", true);
    done.wait(300000);
    return win;
  }();
  return *w;
}

// The longest gap between ticks of a 1 ms timer while `busy()` holds.
template <typename Busy>
double max_block_ms(Busy busy) {
  QElapsedTimer clock;
  clock.start();
  qint64 last = clock.nsecsElapsed(), worst = 0;
  QTimer tick;
  tick.setInterval(1);
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    worst = std::max(worst, now - last);
    last = now;
  });
  tick.start();
  while (busy()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
  return static_cast<double>(worst) / 1e6;
}

void BM_SliderToPreview(benchmark::State& state) {
  MainWindow& w = bunny_window();
  QSlider* t_max = w.style_panel()->t_max_slider();
  int v = 25;
  for (auto _ : state) {
    v = v == 25 ? 30 : 25;
    t_max->setValue(v);
    w.preview()->repaint();
  }
  state.counters["render_ms"] = w.preview()->last_render_ms();
}
BENCHMARK(BM_SliderToPreview)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_UiBlockDuringExtract(benchmark::State& state) {
  MainWindow& w = bunny_window();
  double worst = 0.0;
  for (auto _ : state) {
    w.extract();
    worst = std::max(worst, max_block_ms([&] { return w.extract_job()->running(); }));
  }
  state.counters["max_block_ms"] = worst;
}
BENCHMARK(BM_UiBlockDuringExtract)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_UiBlockDuringDrawing(benchmark::State& state) {
  MainWindow& w = bunny_window();
  RobotPanel* r = w.robot_panel();
  r->set_sim_time_scale(40);
  double worst = 0.0;
  for (auto _ : state) {
    QSignalSpy ended(r, &RobotPanel::drawing_ended);
    r->plan();
    r->draw();
    worst = std::max(worst, max_block_ms([&] { return ended.count() == 0; }));
  }
  state.counters["max_block_ms"] = worst;
}
BENCHMARK(BM_UiBlockDuringDrawing)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName("SuibokuBench");
  QCoreApplication::setApplicationName("suiboku-bench");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
