// The painter's statistics under the preview (ui/painting_summary.hpp): the numbers of the
// painting's picked strokes on its paper, measured here by hand, kept current by every edit, and
// shown under the preview in the window.
#include <QTest>
#include <cmath>

#include "core/strokes/stroke_edits.hpp"
#include "tests/support/strokes.hpp"
#include "ui/main_window.hpp"
#include "ui/painting_summary.hpp"

using namespace suiboku;
using namespace suiboku::ui;

class PaintingSummaryTest : public QObject {
  Q_OBJECT

 private slots:
  void showsThePickedStrokesLengthsOnThePaperAndFollowsEdits() {
    Document doc;
    PaintingSummary summary(doc);
    QCOMPARE(summary.text(), QString("No strokes yet"));
    doc.set_extraction(test::wavy_painting(InkStyle::NoutanThick, 5));
    // By hand: the 1024² image inside the default 200 mm sheet's 10 mm margins is 180/1024 mm a
    // pixel; every wavy stroke has the same length.
    const Polyline2D& line = doc.strokes().strokes[0].shape;
    double px = 0;
    for (std::size_t i = 1; i < line.points.size(); ++i)
      px += (line.points[i] - line.points[i - 1]).norm();
    const long mm = std::lround(px * 180.0 / 1024.0);
    QVERIFY2(summary.text().startsWith("5 strokes"), qPrintable(summary.text()));
    QVERIFY2(
        summary.text().contains(
            QString("median %1 mm, total %2 mm").arg(mm).arg(std::lround(5 * px * 180.0 / 1024.0))),
        qPrintable(summary.text()));
    QVERIFY2(summary.text().contains("0 % under 10 mm"), qPrintable(summary.text()));
    doc.push_edit(edit_delete(doc.strokes(), {doc.strokes().strokes[0].id}));
    QVERIFY2(summary.text().startsWith("4 strokes"), qPrintable(summary.text()));
    doc.undo_stack()->undo();
    QVERIFY2(summary.text().startsWith("5 strokes"), qPrintable(summary.text()));
  }

  void theWindowShowsItUnderThePreview() {
    MainWindow w;
    w.resize(1000, 640);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* summary = w.findChild<PaintingSummary*>("painting_summary");
    QVERIFY(summary);
    QVERIFY(summary->isVisible());
    const QRect preview = w.preview()->geometry(), below = summary->geometry();
    QCOMPARE(summary->parentWidget(), w.preview()->parentWidget());
    QVERIFY(below.top() >= preview.bottom());
    QVERIFY(below.left() < preview.right() && below.right() > preview.left());
  }
};

QTEST_MAIN(PaintingSummaryTest)
#include "test_painting_summary.moc"
