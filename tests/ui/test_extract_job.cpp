// Extract in the background (ui/extract_job.hpp) through the real window: stage-by-stage
// progress, cancel leaves the painting untouched, and the GUI's Extract writes the very project
// file the CLI's `paint` writes for the same mesh, view and options (one pipeline, two faces).
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "core/io/data_files.hpp"
#include "tests/ui/window_fixture.hpp"

using namespace suiboku;
using namespace suiboku::ui;
using namespace suiboku::ui::testing;

class ExtractJobTest : public BunnyWindowTest {
  Q_OBJECT

  QByteArray read(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
  }

  // The CLI's paint of the bunny into `out`; false (with its output logged) when it failed.
  bool cli_paint(const QString& out, const QStringList& view_flags) {
    QProcess cli;
    cli.setProcessChannelMode(QProcess::MergedChannels);
    cli.start(SUIBOKU_CLI, QStringList{"paint", SUIBOKU_MODELS_DIR "/bunny.ply", "-o", out,
                                       "--model", QString::fromStdString(default_model_path())} +
                               view_flags);
    const bool ok = cli.waitForFinished(300000) && cli.exitCode() == 0;
    if (!ok) qWarning("%s", cli.readAll().constData());
    return ok;
  }

 private slots:
  void initTestCase() {
    w_ = shown_window();
    QVERIFY(w_);
  }

  void extractsTheBunnyInTheBackground() {
    QSignalSpy done(w_->extract_job(), &ExtractJob::done);
    QSignalSpy progress(w_->extract_job(), &ExtractJob::progress);
    QVERIFY(w_->open_path(SUIBOKU_MODELS_DIR "/bunny.ply", true));
    QVERIFY(w_->extract_job()->running());
    QVERIFY(done.wait(180000));
    QVERIFY(progress.count() >= 5);  // stage by stage
    QVERIFY(strokes().strokes.size() > 20);
    // The automatic selection: a few long strokes picked, not every polyline.
    QVERIFY(strokes().num_picked() >= 3);
    QVERIFY(strokes().num_picked() < strokes().strokes.size());
    QVERIFY(!w_->document().layers().shaded.empty());
    QVERIFY(w_->document().can_split());
    QVERIFY(!w_->preview()->image().isNull());
  }

  void theGuiAndTheCliWriteTheSameProject() {
    // The default view, as the window extracted it when the mesh was opened.
    const QString gui = dir_.filePath("gui.suiboku"), cli = dir_.filePath("cli.suiboku");
    QVERIFY(w_->save_to(gui));
    QVERIFY(cli_paint(cli, {}));
    const QByteArray a = read(gui), b = read(cli);
    QVERIFY(a.size() > 1000);
    QVERIFY(a == b);
    // Another viewpoint, set in the model view and given to the CLI as flags.
    OrbitView v;
    v.azimuth_deg = 35.0;
    v.elevation_deg = 20.0;
    w_->model_view()->set_view(v);
    QSignalSpy done(w_->extract_job(), &ExtractJob::done);
    w_->extract();
    QVERIFY(done.wait(180000));
    QVERIFY(w_->save_to(gui));
    QVERIFY(cli_paint(cli, {"--azimuth", "35", "--elevation", "20"}));
    const QByteArray c = read(gui), d = read(cli);
    QVERIFY(c != a);  // the view is in the file
    QVERIFY(c == d);
  }

  void extractCanBeCancelled() {
    QSignalSpy cancelled(w_->extract_job(), &ExtractJob::cancelled);
    const StrokeSet before = strokes();
    w_->extract();
    QVERIFY(w_->extract_job()->running());
    w_->extract_job()->cancel();
    QVERIFY(cancelled.wait(60000));
    QVERIFY(strokes() == before);  // the painting is untouched
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(ExtractJobTest)
#include "test_extract_job.moc"
