// One place for failures (ui/failure_report.hpp): guarded() reports what an action throws — as a
// dialog naming the action and core's message, and in the status bar — or, for what the user did
// not start, in the status bar only; nothing is swallowed.
#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>
#include <QTest>

#include "core/base/error.hpp"
#include "ui/failure_report.hpp"

using namespace suiboku;
using namespace suiboku::ui;

class FailureReportTest : public QObject {
  Q_OBJECT

  QMessageBox* dialog(QWidget* w) { return w->findChild<QMessageBox*>("failure_dialog"); }

 private slots:
  void aFailedActionIsADialogAndAStatusLine() {
    QMainWindow w;
    auto* inner = new QWidget;
    w.setCentralWidget(inner);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const bool ok = guarded(inner, "Export PNG", [] { throw Error("out.png: cannot write"); });
    QVERIFY(!ok);
    QMessageBox* box = dialog(&w);
    QVERIFY(box);
    QVERIFY(box->isVisible());  // opened, not exec()ed: we are back here already
    QCOMPARE(box->windowTitle(), QString("Export PNG failed"));
    QCOMPARE(box->text(), QString("out.png: cannot write"));
    QVERIFY(w.statusBar()->currentMessage().contains("out.png: cannot write"));
    box->close();
  }

  void aNoteOrABackgroundFailureGoesToTheStatusBarOnly() {
    QMainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(!guarded(
        &w, "Autosave", [] { throw std::runtime_error("disk full"); }, Report::StatusBar));
    QVERIFY(!dialog(&w));
    QCOMPARE(w.statusBar()->currentMessage(), QString("Autosave failed: disk full"));
    report_note(&w, "Extract cancelled");
    QCOMPARE(w.statusBar()->currentMessage(), QString("Extract cancelled"));
    int ran = 0;
    QVERIFY(guarded(&w, "Save", [&] { ++ran; }));
    QCOMPARE(ran, 1);
    QVERIFY(!dialog(&w));
  }

  // What a worker hands to the UI thread: the message, or nothing when the action returned.
  void failureOfIsTheMessageOrNothing() {
    int ran = 0;
    QVERIFY(failure_of([&] { ++ran; }).isEmpty());
    QCOMPARE(ran, 1);
    QCOMPARE(failure_of([] { throw Error("sheet.json: marks: missing"); }),
             QString("sheet.json: marks: missing"));
    QCOMPARE(failure_of([] { throw std::runtime_error("bad_alloc"); }), QString("bad_alloc"));
    // A failure with no message still reads as one.
    QCOMPARE(failure_of([] { throw Error(""); }), QString("failed"));
  }
};

QTEST_MAIN(FailureReportTest)
#include "test_failure_report.moc"
