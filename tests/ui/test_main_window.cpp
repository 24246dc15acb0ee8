// The main window (ui/main_window.hpp): a dropped project opens, save / reopen / export, and an
// autosave recovered after a "crash".
#include <QComboBox>
#include <QDropEvent>
#include <QMessageBox>
#include <QMimeData>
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

class MainWindowTest : public BunnyWindowTest {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(open_bunny()); }

  void opensAProjectDroppedOnTheWindow() {
    const QString file = dir_.filePath("dropped.suiboku");
    QVERIFY(w_->save_to(file));
    MainWindow other;
    QMimeData data;
    data.setUrls({QUrl::fromLocalFile(file)});
    QVERIFY(other.open_dropped(data));
    QCOMPARE(other.document().file(), std::filesystem::path(file.toStdString()));
    QVERIFY(other.document().strokes() == strokes());
  }

  void savesReopensExportsAndRecovers() {
    const QString file = dir_.filePath("bunny.suiboku");
    QVERIFY(w_->save_to(file));
    QVERIFY(!w_->document().modified());
    MainWindow other;
    QVERIFY(other.open_path(file, true));
    QVERIFY(other.document().strokes() == strokes());
    // Export.
    const QString png = dir_.filePath("painting.png"), svg = dir_.filePath("painting.svg");
    QVERIFY(w_->export_png(png));
    QVERIFY(w_->export_svg(svg));
    QImage exported(png);
    QVERIFY(!exported.isNull());
    QVERIFY(exported.width() > 500);
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QCOMPARE(static_cast<std::size_t>(text.count("<path")), strokes().num_picked());
    // An edit, autosaved, "crash", recovered.
    w_->canvas()->set_tool(Tool::Pick);
    use(Tool::Delete);
    std::optional<Eigen::Vector2f> at;
    for (const Stroke& s : strokes().strokes)
      if (s.picked && (at = clear_point(strokes(), s, 8))) break;
    QVERIFY(at);
    click(*at);
    QVERIFY(w_->document().modified());
    w_->autosave_now();
    const QString left = MainWindow::pending_recovery();
    QCOMPARE(left, file + ".autosave");
    MainWindow after_crash;
    QVERIFY(after_crash.recover(left));
    QVERIFY(after_crash.document().strokes() == strokes());
  }

  void aFailedExportIsADialogNamingTheFile() {
    const QString bad = dir_.filePath("no/such/folder/painting.png");
    QVERIFY(!w_->export_png(bad));
    auto* box = w_->findChild<QMessageBox*>("failure_dialog");
    QVERIFY(box);
    QVERIFY(box->isVisible());
    QVERIFY2(box->text().contains("painting.png"), qPrintable(box->text()));
    box->close();
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
