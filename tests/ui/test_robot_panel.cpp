// The robot panel (ui/robot_panel.hpp) on the simulated Dobot: plan, draw, pause at a stroke end,
// resume from the journal to the end, the arm over the preview, ink on the simulated paper.
#include <QComboBox>
#include <QSignalSpy>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "tests/ui/window_fixture.hpp"

using namespace suiboku;
using namespace suiboku::ui;
using namespace suiboku::ui::testing;

class RobotPanelTest : public BunnyWindowTest {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(open_bunny()); }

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
    r->draw(true);
    QVERIFY(ended.wait(120000));
    QVERIFY2(ended[1][0].toString().startsWith("finished"), qPrintable(ended[1][0].toString()));
    QVERIFY(!r->resume_button()->isEnabled());
    // The simulated arm's paper, shown in the panel, has ink on it.
    const QImage paper = r->sim_paper().convertToFormat(QImage::Format_Grayscale8);
    QVERIFY(!paper.isNull());
    int ink = 0;
    for (int y = 0; y < paper.height(); ++y)
      for (int x = 0; x < paper.width(); ++x) ink += qGray(paper.pixel(x, y)) < 150;
    QVERIFY(ink > 1000);
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(RobotPanelTest)
#include "test_robot_panel.moc"
