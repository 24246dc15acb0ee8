// The path field (ui/path_field.hpp): the robot panel's calibration path shows its start
// and its file name, elided in the middle, and the whole path in its tooltip.
#include "ui/path_field.hpp"

#include <QApplication>
#include <QTest>

#include "ui/ink_preview.hpp"
#include "ui/robot_panel.hpp"

using namespace suiboku::ui;

class PathFieldTest : public QObject {
  Q_OBJECT

 private slots:
  void elidesInTheMiddleAndTellsTheWholePath() {
    const QString path =
        "/home/artist/projects/suiboku/calibrations/2026-12-17/studio-north/"
        "magician-with-the-long-brush/calibration.json";
    PathField field(path);
    field.resize(220, field.sizeHint().height());
    field.show();
    QVERIFY(QTest::qWaitForWindowExposed(&field));
    QCOMPARE(field.text(), path);
    QCOMPARE(field.toolTip(), path);
    const QString shown = field.shown_text();
    QVERIFY2(shown.size() < path.size() && shown.contains(QChar(0x2026)), qPrintable(shown));
    QVERIFY2(shown.startsWith("/home") && shown.endsWith("calibration.json"), qPrintable(shown));
    QVERIFY(field.fontMetrics().horizontalAdvance(shown) <= field.width());
    // A new path: the tooltip follows; a short one is shown whole.
    field.setText("/tmp/c.json");
    QCOMPARE(field.toolTip(), QString("/tmp/c.json"));
    QCOMPARE(field.shown_text(), QString("/tmp/c.json"));
  }

  void theRobotPanelsCalibrationIsAPathField() {
    Document doc;
    InkPreview preview(doc);
    RobotPanel panel(doc, preview);
    auto* field = panel.findChild<PathField*>("calibration");
    QVERIFY(field != nullptr);
    QVERIFY(field->text().endsWith("calibration.json"));
    QCOMPARE(field->toolTip(), field->text());
  }
};

QTEST_MAIN(PathFieldTest)
#include "test_path_field.moc"
