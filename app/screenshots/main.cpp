// suiboku-screenshots OUTDIR — the user guide's screenshots (docs/user-guide.md), taken of the real
// application: the main window on the bunny, each tool in use, the robot panel during and after a
// drawing on the simulated Dobot. scripts/make_user_guide_figures.sh runs it under Xvfb.
#include <QApplication>
#include <QDir>
#include <QSignalSpy>
#include <QTest>

#include "ui/main_window.hpp"

using namespace suiboku;
using namespace suiboku::ui;

namespace {

void shoot(QWidget& w, const QString& file) {
  QCoreApplication::processEvents();
  w.grab().save(file);
  std::printf("wrote %s\n", qPrintable(file));
}

const Stroke* longest(const StrokeSet& set, bool picked) {
  const Stroke* best = nullptr;
  for (const Stroke& s : set.strokes)
    if (s.picked == picked && (!best || s.shape.points.size() > best->shape.points.size()))
      best = &s;
  return best;
}

// Any screen: the smallest window, and a 2560 × 1440 one; then back to the usual size.
void shoot_window_sizes(MainWindow& w, const QDir& out) {
  for (const auto& [size, name] : {std::pair{QSize(1000, 640), "window_1000x640.png"},
                                   std::pair{QSize(2560, 1440), "window_2560x1440.png"}}) {
    w.resize(size);
    QTest::qWait(300);
    shoot(w, out.filePath(name));
  }
  w.resize(1600, 1000);
  QTest::qWait(300);
}

// Each tool in use on the canvas, clicking the middle of the longest picked or unpicked stroke.
void shoot_tools(MainWindow& w, const QDir& out) {
  StrokeCanvas& canvas = *w.canvas();
  const auto click = [&](const Eigen::Vector2f& p) {
    QTest::mouseClick(&canvas, Qt::LeftButton, {}, canvas.to_widget(p).toPoint());
  };
  const auto middle = [](const Stroke& s) { return s.shape.points[s.shape.points.size() / 2]; };
  // Select: the longest picked stroke, highlighted; the stroke panel shows its values.
  w.tool_action(Tool::Select)->trigger();
  click(middle(*longest(w.document().strokes(), true)));
  shoot(w, out.filePath("tool_select.png"));
  // Hover: the stroke under the cursor highlighted, told in the status bar.
  QTest::mouseMove(&canvas,
                   canvas.to_widget(middle(*longest(w.document().strokes(), false))).toPoint());
  QTest::qWait(300);  // the pointer's motion event comes back from the X server
  shoot(w, out.filePath("hover.png"));
  // Pick: an inside stroke picked.
  w.tool_action(Tool::Pick)->trigger();
  click(middle(*longest(w.document().strokes(), false)));
  shoot(w, out.filePath("tool_pick.png"));
  // Merge: the first stroke chosen, waiting for the second.
  w.tool_action(Tool::Merge)->trigger();
  click(middle(*longest(w.document().strokes(), true)));
  shoot(w, out.filePath("tool_merge.png"));
  // Insert: points clicked, not yet finished.
  w.tool_action(Tool::Insert)->trigger();
  const Camera& cam = w.document().project().camera;
  const float x0 = 0.08f * static_cast<float>(cam.width),
              y0 = 0.9f * static_cast<float>(cam.height);
  for (int k = 0; k < 5; ++k)
    click({x0 + 60.0f * static_cast<float>(k), y0 - 25.0f * static_cast<float>(k % 2)});
  shoot(w, out.filePath("tool_insert.png"));
  QTest::keyClick(&canvas, Qt::Key_Return);
}

// The robot panel, drawing on the simulated Dobot, then done with its paper; false when the
// drawing does not end.
bool shoot_robot(MainWindow& w, const QDir& out) {
  RobotPanel& robot = *w.robot_panel();
  robot.set_sim_time_scale(20);
  robot.plan();
  QSignalSpy ended(&robot, &RobotPanel::drawing_ended);
  robot.draw();
  for (int k = 0; k < 400 && !w.preview()->arm(); ++k) QTest::qWait(10);
  QTest::qWait(1500);
  shoot(w, out.filePath("robot_drawing.png"));
  if (!ended.wait(300000)) return false;
  QTest::qWait(200);
  shoot(robot, out.filePath("robot_done.png"));
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName("SuibokuScreenshots");
  QCoreApplication::setApplicationName("suiboku-screenshots");
  if (argc != 2) {
    std::fprintf(stderr, "usage: suiboku-screenshots OUTDIR\n");
    return 2;
  }
  const QDir out(argv[1]);
  QDir().mkpath(out.path());
  MainWindow w;
  w.resize(1600, 1000);
  w.show();
  QSignalSpy done(w.extract_job(), &ExtractJob::done);
  if (!w.open_path(SUIBOKU_MODELS_DIR "/bunny.ply", true) || !done.wait(300000)) return 1;
  QTest::qWait(200);
  shoot(w, out.filePath("window.png"));
  shoot_window_sizes(w, out);
  shoot_tools(w, out);
  // The splitting ratio moved to 320.
  w.style_panel()->mu_slider()->setValue(320);
  shoot(w, out.filePath("mu_320.png"));
  w.document().undo_stack()->undo();
  if (!shoot_robot(w, out)) return 1;
  w.document().undo_stack()->setClean();
  return 0;
}
