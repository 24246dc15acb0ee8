// Responsiveness of the desktop application on the bunny (offscreen platform, real widgets):
//   BM_SliderToPreview        a width-slider step → the edit → the ink preview re-rendered and
//                             repainted (synchronously), per step
//   BM_UiBlockDuringExtract   the longest the UI thread went without serving a 1 ms timer while
//                             Extract ran in the background (one extraction per iteration)
//   BM_UiBlockDuringDrawing   the same while the robot panel drew the bunny on dobot-sim
//                             (time scale 40)
//   BM_OrbitStepToOverlay     one orbit step of the mouse (a left-button move on the model view)
//                             → the shading rendered, the view's visible lines computed on the
//                             live view's worker and the overlay repainted
//   BM_OrbitPauseToPainting512  the last orbit step → the 100 ms pause → the auto-selected
//                             painting of the view at 512² on the preview, repainted
//   BM_ExtractToScreen1024    Extract at 1024² from the warm view session → strokes on the
//                             canvas and the preview, repainted
//   BM_UiBlockDuringOrbit     the longest the UI thread went without serving a 1 ms timer during
//                             a 20-step drag at 60 Hz, its overlays and the painting after it
//   BM_CancelSlowMeshLoad     Cancel on a mesh load in flight (a 10⁶-vertex OBJ, 30 ms into its
//                             read) → the job's cancelled signal: its budget is 1 s
//   BM_CloseWindowDuringLoad  closing and destroying the window during that load: budget 2 s
// The "max_block_ms" counters are the instrumented event-loop latency. The close and cancel
// budgets live here, not in the QtTests, which assert that the read was abandoned (CPU time).
#include <benchmark/benchmark.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QTimer>

#include "core/base/huge_page_allocator.hpp"
#include "tests/support/mesh_files.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/ui/ui_block_meter.hpp"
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
    QElapsedTimer waited;  // the warm session, built after the first extraction
    waited.start();
    while (!win->live_view()->session() && waited.elapsed() < 120000)
      QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 20);
    return win;
  }();
  return *w;
}

// The longest gap between ticks of a 1 ms timer while `busy()` holds.
template <typename Busy>
double max_block_ms(Busy busy) {
  const suiboku::test::UiBlockMeter meter;
  // Blocks until the next event (a tick at the latest): processEvents with a time limit would spin
  // and take a core from the workers it waits for.
  while (busy()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
  return meter.worst_ms();
}

void send_mouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  QMouseEvent e(type, at, w->mapToGlobal(at), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

// Orbit steps of the mouse on the model view, `dx` px each, back and forth.
struct Orbit {
  explicit Orbit(ModelView* m) : view(m), at(m->width() / 2.0, m->height() / 2.0) {
    send_mouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton);
  }
  ~Orbit() { send_mouse(view, QEvent::MouseButtonRelease, at, Qt::NoButton); }
  void step(double dx = 4.0) {
    if (++steps % 40 == 0) sign = -sign;
    at += QPointF(sign * dx, 0.0);
    send_mouse(view, QEvent::MouseMove, at, Qt::LeftButton);
  }
  ModelView* view;
  QPointF at;
  int steps = 0;
  double sign = 1.0;
};

// Runs events, sleeping between them (a 2 ms timer wakes the loop), until `until()` holds.
template <typename Until>
void run_events_until(Until until) {
  QTimer wake;
  wake.start(2);
  while (!until()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
}

void BM_OrbitStepToOverlay(benchmark::State& state) {
  MainWindow& w = bunny_window();
  ModelView* m = w.model_view();
  Orbit orbit(m);
  double repaint_ms = 0.0;
  for (auto _ : state) {
    const int before = m->overlay_count();
    orbit.step();
    run_events_until([&] { return m->overlay_count() > before && !w.live_view()->overlay_busy(); });
    QElapsedTimer t;
    t.start();
    m->repaint();
    repaint_ms = static_cast<double>(t.nsecsElapsed()) / 1e6;
  }
  state.counters["repaint_ms"] = repaint_ms;
  state.counters["shading_ms"] = m->last_render_ms();
  state.counters["lines"] = static_cast<double>(m->overlay()->polylines.size());
}
BENCHMARK(BM_OrbitStepToOverlay)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OrbitPauseToPainting512(benchmark::State& state) {
  MainWindow& w = bunny_window();
  ModelView* m = w.model_view();
  InkPreview* preview = w.preview();
  Orbit orbit(m);
  for (auto _ : state) {
    preview->show_document();
    orbit.step(10.0);  // the last step before the pause
    run_events_until([&] {
      const auto& v = preview->view_painting();
      return v && v->orbit && v->orbit->azimuth_deg == m->view().azimuth_deg;
    });
    preview->repaint();
  }
  state.counters["strokes"] = static_cast<double>(preview->view_painting()->strokes.num_picked());
}
BENCHMARK(BM_OrbitPauseToPainting512)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ExtractToScreen1024(benchmark::State& state) {
  MainWindow& w = bunny_window();
  double worker_ms = 0.0, screen_ms = 0.0;
  for (auto _ : state) {
    QElapsedTimer t;
    t.start();
    qint64 worker_ns = 0;
    QSignalSpy done(w.extract_job(), &ExtractJob::done);
    const auto c =
        QObject::connect(w.extract_job(), &ExtractJob::done, [&] { worker_ns = t.nsecsElapsed(); });
    w.extract();
    run_events_until([&] { return done.count() > 0; });
    QObject::disconnect(c);
    w.canvas()->repaint();
    w.preview()->repaint();
    worker_ms += static_cast<double>(worker_ns) / 1e6;
    screen_ms += static_cast<double>(t.nsecsElapsed() - worker_ns) / 1e6;
  }
  // The worker's share (until the result reaches the UI thread) and the UI thread's after it.
  state.counters["worker_ms"] = worker_ms / static_cast<double>(state.iterations());
  state.counters["ui_ms"] = screen_ms / static_cast<double>(state.iterations());
  state.counters["warm_session"] = w.live_view()->session() != nullptr;
  state.counters["width"] = w.document().project().camera.width;
}
BENCHMARK(BM_ExtractToScreen1024)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_UiBlockDuringOrbit(benchmark::State& state) {
  MainWindow& w = bunny_window();
  ModelView* m = w.model_view();
  double worst = 0.0;
  for (auto _ : state) {
    worst = std::max(worst, max_block_ms([&, steps = 0, orbit = std::make_shared<Orbit>(m),
                                          clock = QElapsedTimer()]() mutable {
                       if (!clock.isValid()) clock.start();
                       if (steps < 20 && clock.elapsed() >= steps * 16) {
                         orbit->step();
                         ++steps;
                       }
                       if (steps == 20) orbit.reset();  // released: the pause, then the painting
                       return steps < 20 || w.live_view()->overlay_busy() ||
                              w.live_view()->painting_busy() || clock.elapsed() < 20 * 16 + 200;
                     }));
  }
  state.counters["max_block_ms"] = worst;
}
BENCHMARK(BM_UiBlockDuringOrbit)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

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

const QString& slow_obj() {
  static const suiboku::test::TempDir dir;
  static const QString path =
      QString::fromStdString(suiboku::test::write_slow_obj(dir.path()).string());
  return path;
}

void BM_CancelSlowMeshLoad(benchmark::State& state) {
  MainWindow w;
  for (auto _ : state) {
    state.PauseTiming();
    QSignalSpy cancelled(w.extract_job(), &ExtractJob::cancelled);
    w.open_path(slow_obj(), true);
    QTest::qWait(30);
    state.ResumeTiming();
    w.extract_job()->cancel();
    cancelled.wait(60000);
  }
}
BENCHMARK(BM_CancelSlowMeshLoad)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);

void BM_CloseWindowDuringLoad(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    auto w = std::make_unique<MainWindow>();
    w->show();
    w->open_path(slow_obj(), true);
    QTest::qWait(30);
    state.ResumeTiming();
    w->close();
    w.reset();
  }
}
BENCHMARK(BM_CloseWindowDuringLoad)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  suiboku::use_huge_pages_for_large_mats();  // as the application's main does
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName("SuibokuBench");
  QCoreApplication::setApplicationName("suiboku-bench");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
