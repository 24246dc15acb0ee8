// The robot panel (ui/robot_panel.hpp) on the simulated Dobot: plan, draw, pause at a stroke end,
// resume from the journal to the end, the arm over the preview, ink on the simulated paper; and
// the window closing while a drawing runs without sitting it out.
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "tests/support/sim_process.hpp"
#include "tests/support/strokes.hpp"
#include "tests/ui/window_fixture.hpp"

using namespace suiboku;
using namespace suiboku::ui;
using namespace suiboku::ui::testing;

// Closing stops the drawing (an emergency stop) instead of waiting for it: the drawing at real
// time would take minutes, so a bound far above the design's second still tells the two apart,
// and it holds on a machine loaded many times over. The close's speed is the benchmarks'.
constexpr qint64 kCloseBoundMs = 20000;

class RobotPanelTest : public BunnyWindowTest {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QSettings().remove("robot/port");  // another run's typed port
    QVERIFY(open_bunny());
  }

  // An empty port is refused by name before anything moves or is remembered.
  void anEmptyPortIsRefusedBeforeTheArmMoves() {
    RobotPanel* r = w_->robot_panel();
    const QVariant remembered = QSettings().value("robot/port");
    r->ports()->setEditText("  ");
    QVERIFY(r->plan());
    r->draw();
    QVERIFY(!r->drawing());
    QCOMPARE(QSettings().value("robot/port"), remembered);  // nothing remembered
    QVERIFY(w_->statusBar()->currentMessage().contains("name the arm's port"));
    for (QWidget* box : QApplication::topLevelWidgets())
      if (box->objectName() == "failure_dialog") box->close();
    for (QMessageBox* box : w_->findChildren<QMessageBox*>("failure_dialog")) box->close();
    r->refresh_ports();
  }

  // A typed port — here dobot-sim's pseudo-terminal, which no port listing shows — is drawn on
  // and remembered: a panel made afterwards offers it first.
  void aTypedPortIsDrawnOnAndRemembered() {
    test::SimProcess sim(SUIBOKU_DOBOT_SIM, {"--time-scale", "40"});
    const QString port = QString::fromStdString(sim.port());
    QVERIFY(!port.isEmpty());
    RobotPanel* r = w_->robot_panel();
    r->ports()->setEditText(port);
    QVERIFY(r->plan());
    QSignalSpy ended(r, &RobotPanel::drawing_ended);
    r->draw();
    QVERIFY(ended.wait(180000));
    QVERIFY2(ended[0][0].toString().startsWith("finished"), qPrintable(ended[0][0].toString()));
    QCOMPARE(QSettings().value("robot/port").toString(), port);
    RobotPanel again(w_->document(), *w_->preview());
    QCOMPARE(again.ports()->currentText(), port);
    // Back to the simulator for the tests after this one, and for the next run.
    QSettings().remove("robot/port");
    r->refresh_ports();
    QCOMPARE(r->ports()->currentData().toString(), QString("sim"));
    QFile::remove(QString::fromStdString(r->journal_path().string()));
  }

  void drawsOnTheSimulatedDobotThroughTheRobotPanel() {
    RobotPanel* r = w_->robot_panel();
    r->set_sim_time_scale(40);
    QCOMPARE(r->ports()->currentData().toString(), QString("sim"));
    QVERIFY(r->plan());
    QVERIFY(r->summary()->text().contains("dips"));
    QSignalSpy ended(r, &RobotPanel::drawing_ended);
    // Draw, pause at a stroke end once the arm is under way, then resume from the journal.
    r->draw();
    QVERIFY(r->drawing());
    bool saw_arm = false;
    for (int waited = 0; ended.count() == 0 && waited < 120000; waited += 20) {
      QTest::qWait(20);
      if (w_->preview()->arm()) {
        saw_arm = true;
        r->pause();
      }
    }
    QCOMPARE(ended.count(), 1);
    QVERIFY2(ended[0][0].toString().startsWith("paused"), qPrintable(ended[0][0].toString()));
    QVERIFY(saw_arm);                          // the arm's position was drawn over the preview
    QVERIFY(r->resume_button()->isEnabled());  // the journal holds an unfinished drawing
    // The progress bar counts the whole plan's strokes: K of N at the pause, K of N
    // again right after Resume, never less while it goes on, all of it at the end.
    const auto* bar = r->findChild<QProgressBar*>();
    QVERIFY(bar);
    const QStringList words = ended[0][0].toString().split(' ');  // "paused after K of N strokes"
    const int k = words.value(2).toInt(), n = words.value(4).toInt();
    QVERIFY2(n > 0 && k > 0 && k < n, qPrintable(ended[0][0].toString()));
    const int at_pause = bar->maximum() * k / n;
    QTRY_COMPARE(bar->value(), at_pause);
    r->draw(true);
    QCOMPARE(bar->value(), at_pause);
    for (int waited = 0; ended.count() == 1 && waited < 120000; waited += 20) {
      QTest::qWait(20);
      QVERIFY2(bar->value() >= at_pause, qPrintable(QString::number(bar->value())));
    }
    QCOMPARE(ended.count(), 2);
    QVERIFY2(ended[1][0].toString().startsWith("finished"), qPrintable(ended[1][0].toString()));
    QTRY_COMPARE(bar->value(), bar->maximum());
    QVERIFY(!r->resume_button()->isEnabled());
    // The simulated arm's paper, shown in the panel, has ink on it.
    const QImage paper = r->sim_paper().convertToFormat(QImage::Format_Grayscale8);
    QVERIFY(!paper.isNull());
    int ink = 0;
    for (int y = 0; y < paper.height(); ++y)
      for (int x = 0; x < paper.width(); ++x) ink += qGray(paper.pixel(x, y)) < 150;
    QVERIFY(ink > 1000);
  }

  void theWindowClosesWithoutSittingOutADrawing() {
    RobotPanel* r = w_->robot_panel();
    r->set_sim_time_scale(1);  // real time: the drawing would take minutes
    QVERIFY(w_->save_to(dir_.filePath("closing.suiboku")));  // nothing to ask on closing
    QVERIFY(r->plan());
    r->draw();
    QVERIFY(r->drawing());
    for (int waited = 0; !w_->preview()->arm() && waited < 60000; waited += 20) QTest::qWait(20);
    QVERIFY(w_->preview()->arm());  // the arm is under way
    QVERIFY(r->drawing());
    QElapsedTimer t;
    t.start();
    QVERIFY(w_->close());
    w_.reset();  // the drawing is stopped and joined, dobot-sim ended
    QVERIFY2(t.elapsed() < kCloseBoundMs, qPrintable(QString::number(t.elapsed()) + " ms"));
  }

  void theWindowClosesWithoutSittingOutADrawingJustStarted() {
    auto w = shown_window();
    QVERIFY(w);
    Extraction e;
    e.project.camera.width = e.project.camera.height = 1024;
    e.project.strokes = test::wavy_strokes(InkStyle::NoutanThick, 4);
    w->document().set_extraction(std::move(e));
    w->document().save(dir_.filePath("started.suiboku").toStdString());  // nothing to ask
    RobotPanel* r = w->robot_panel();
    r->set_sim_time_scale(1);
    QVERIFY(r->plan());
    r->draw();  // closed at once: a stop asked before the worker has its client is kept
    QVERIFY(r->drawing());
    QElapsedTimer t;
    t.start();
    QVERIFY(w->close());
    w.reset();
    QVERIFY2(t.elapsed() < kCloseBoundMs, qPrintable(QString::number(t.elapsed()) + " ms"));
  }

  // The preview as the arm paints it — the calibrated sheet, the lagging brush's
  // contact, led or not — without touching the painting.
  void thePreviewShowsWhatTheLaggingBrushPaints() {
    if (!w_) QVERIFY(open_bunny());  // the slots before closed theirs
    RobotPanel* r = w_->robot_panel();
    QTemporaryDir dir;
    Calibration lagging;
    lagging.lag = {0.5, 0.3, 1.0};
    const QString file = dir.filePath("lag.json");
    {
      QFile f(file);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(QByteArray::fromStdString(calibration_to_json(lagging)));
    }
    auto* path = r->findChild<QLineEdit*>("calibration");
    QVERIFY(path);
    const QString before_path = path->text();
    path->setText(file);
    const int edits = w_->document().undo_stack()->count();
    const QSize digital = w_->preview()->image().size();
    r->physical_preview()->setChecked(true);
    QVERIFY(w_->preview()->physical());
    QVERIFY2(w_->preview()->physical_problem().isEmpty(),
             qPrintable(w_->preview()->physical_problem()));
    // The calibrated sheet (120 × 100 mm at 150 dpi), not the project's 200 mm paper.
    const QSize sheet = w_->preview()->image().size();
    QCOMPARE(sheet, QSize(709, 591));
    QVERIFY(sheet != digital);
    const QImage led = w_->preview()->image();
    r->lead()->setChecked(false);
    const QImage cut = w_->preview()->image();
    QCOMPARE(cut.size(), led.size());
    int differ = 0;
    for (int y = 0; y < led.height(); ++y)
      for (int x = 0; x < led.width(); ++x) differ += led.pixel(x, y) != cut.pixel(x, y);
    QVERIFY2(differ > 200, qPrintable(QString::number(differ)));  // the lag shows
    r->lead()->setChecked(true);
    r->physical_preview()->setChecked(false);
    QVERIFY(!w_->preview()->physical());
    QCOMPARE(w_->preview()->image().size(), digital);
    QCOMPARE(w_->document().undo_stack()->count(), edits);  // a preview, not an edit
    path->setText(before_path);
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(RobotPanelTest)
#include "test_robot_panel.moc"
