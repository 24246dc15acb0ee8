// The main window (ui/main_window.hpp): a dropped project opens, save / reopen / export, an
// autosave recovered after a "crash"; and the reopening: a saved project comes back with
// its model shown at the saved orbit, pan and zoom, and Extract reproduces the saved view; a
// project moved with its mesh reopens; a missing mesh is asked for, a changed one warned about;
// a fixed camera is shown until the view moves; another mesh opened is an untitled painting.
#include <QApplication>
#include <QComboBox>
#include <QDropEvent>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <fstream>

#include "core/pipeline/project.hpp"
#include "core/pipeline/view_camera.hpp"

#include "tests/ui/window_fixture.hpp"

using namespace suiboku;
using namespace suiboku::ui;
using namespace suiboku::ui::testing;

class MainWindowTest : public BunnyWindowTest {
  Q_OBJECT

  // Runs `start` and waits for the extraction it starts.
  template <class Start>
  static bool extracted(MainWindow& w, Start&& start) {
    QSignalSpy done(w.extract_job(), &ExtractJob::done);
    return start() && done.wait(180000);
  }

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

  void aSavedProjectReopensWithItsModelAndExtractReproducesTheSavedView() {
    // The teapot in a folder of its own, extracted at a moved, panned and zoomed view, saved.
    QVERIFY(QDir(dir_.path()).mkpath("a"));
    QVERIFY(QFile::copy(SUIBOKU_MODELS_DIR "/teapot.ply", dir_.filePath("a/teapot.ply")));
    auto first = shown_window();
    QVERIFY(first);
    QVERIFY(
        extracted(*first, [&] { return first->open_path(dir_.filePath("a/teapot.ply"), true); }));
    OrbitView view;
    view.azimuth_deg = 70;
    view.elevation_deg = 25;
    first->model_view()->set_view(view, {0.06, -0.04}, 1.3);
    QVERIFY(extracted(*first, [&] {
      first->extract();
      return true;
    }));
    QCOMPARE(first->document().project().zoom, 1.3);
    QVERIFY(first->save_to(dir_.filePath("a/teapot.suiboku")));
    const Project saved = first->document().project();
    close_window(first);
    // The folder moves whole: the mesh is found relative to the project.
    QVERIFY(QDir(dir_.path()).rename("a", "b"));
    MainWindow again;
    QSignalSpy loaded(again.mesh_job(), &MeshJob::loaded);
    QVERIFY(again.open_path(dir_.filePath("b/teapot.suiboku"), true));
    QVERIFY(loaded.wait(60000));
    QVERIFY(again.model_view()->has_mesh());  // the original model, at the saved view
    QCOMPARE(again.model_view()->view().azimuth_deg, 70.0);
    QCOMPARE(again.model_view()->view().elevation_deg, 25.0);
    QVERIFY(again.model_view()->pan() == Eigen::Vector2d(0.06, -0.04));
    QCOMPARE(again.model_view()->zoom(), 1.3);
    QCOMPARE(again.document().layers().shaded.cols, saved.camera.width);
    QVERIFY(!again.document().modified());
    // Extract re-extracts the saved view: the same camera and, nothing edited, the same strokes.
    QVERIFY(extracted(again, [&] {
      again.extract();
      return true;
    }));
    const Project& re = again.document().project();
    QVERIFY(re.camera.world_to_camera == saved.camera.world_to_camera);
    QCOMPARE(re.camera.focal_px, saved.camera.focal_px);
    QVERIFY(re.camera.principal_px == saved.camera.principal_px);
    QCOMPARE(re.camera.width, saved.camera.width);
    QCOMPARE(re.camera.height, saved.camera.height);
    QVERIFY(re.pan == saved.pan);
    QCOMPARE(re.zoom, saved.zoom);
    QVERIFY(re.strokes == saved.strokes);
    QVERIFY(!saved.strokes.strokes.empty());
    QCOMPARE(std::filesystem::path(re.mesh_path).filename().string(), std::string("teapot.ply"));
    again.document().undo_stack()->setClean();
  }

  void aMissingMeshIsAskedForAndAChangedOneIsWarnedAboutNamingTheFile() {
    QVERIFY(QDir(dir_.path()).mkpath("c"));
    const QString mesh = dir_.filePath("c/pot.ply"), project = dir_.filePath("c/pot.suiboku");
    QVERIFY(QFile::copy(SUIBOKU_MODELS_DIR "/teapot.ply", mesh));
    QVERIFY(QFile::copy(SUIBOKU_MODELS_DIR "/teapot.ply", dir_.filePath("located.ply")));
    {
      auto w = shown_window();
      QVERIFY(w);
      QVERIFY(extracted(*w, [&] { return w->open_path(mesh, true); }));
      QVERIFY(w->save_to(project));
      close_window(w);
    }
    // Missing: the hook is asked with the recorded path, and the located mesh is loaded.
    QVERIFY(QFile::remove(mesh));
    {
      MainWindow w;
      QStringList asked;
      w.set_locate_mesh([&](const QString& missing) {
        asked << missing;
        return dir_.filePath("located.ply");
      });
      QSignalSpy loaded(w.mesh_job(), &MeshJob::loaded);
      QVERIFY(w.open_path(project, true));
      QCOMPARE(asked.size(), 1);
      QVERIFY2(asked[0].endsWith("pot.ply"), qPrintable(asked[0]));
      QVERIFY(loaded.wait(60000));
      QVERIFY(w.model_view()->has_mesh());
      QCOMPARE(QString::fromStdString(w.document().project().mesh_path.string()),
               dir_.filePath("located.ply"));
      QVERIFY(w.document().modified());  // the new place is worth saving
      w.document().undo_stack()->setClean();
      w.document().save(project.toStdString());
    }
    // Changed since it was saved: a warning box naming the file; the strokes are kept.
    {
      std::ofstream(dir_.filePath("located.ply").toStdString(), std::ios::app) << "\n";
      MainWindow w;
      w.show();
      int asked = 0;
      w.set_locate_mesh([&](const QString&) {
        ++asked;
        return QString();
      });
      QVERIFY(w.open_path(project, true));
      QCOMPARE(asked, 0);
      auto* box = w.findChild<QMessageBox*>("warning_dialog");
      QVERIFY(box);
      QVERIFY(box->isVisible());
      QVERIFY2(box->text().contains("located.ply") && box->text().contains("changed"),
               qPrintable(box->text()));
      QVERIFY(!w.document().strokes().strokes.empty());
      box->close();
      w.mesh_job()->cancel();
    }
  }

  void aFixedCameraProjectShowsItsCameraUntilTheViewMoves() {
    // The bunny's project saved with a fixed camera and no orbit, as `paint --camera` writes it.
    Project fixed = w_->document().project();
    OrbitView side;
    side.azimuth_deg = 60;
    side.elevation_deg = 20;
    fixed.camera = view_camera(*w_->document().layers().mesh, side, {0, 0}, 1.0, fixed.camera.width,
                               fixed.camera.height);
    fixed.orbit.reset();
    const QString file = dir_.filePath("fixed.suiboku");
    save_project(file.toStdString(), fixed);
    MainWindow w;
    w.resize(900, 700);
    QSignalSpy loaded(w.mesh_job(), &MeshJob::loaded);
    QVERIFY2(w.open_path(file, true), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(loaded.wait(60000));
    ModelView* view = w.model_view();
    QVERIFY(view->fixed_camera().has_value());
    QVERIFY(view->fixed_camera()->world_to_camera == fixed.camera.world_to_camera);
    QCOMPARE(view->fixed_camera()->focal_px, fixed.camera.focal_px);
    // A drag leaves the camera for the orbit looking the same way, turned by the drag only
    // (half a degree a pixel): not the default orbit.
    const QPointF at(100, 100);
    QMouseEvent press(QEvent::MouseButtonPress, at, view->mapToGlobal(at), Qt::LeftButton,
                      Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view, &press);
    const QPointF to(104, 100);
    QMouseEvent move(QEvent::MouseMove, to, view->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(view, &move);
    QVERIFY(!view->fixed_camera().has_value());
    QVERIFY2(std::abs(view->view().azimuth_deg - 58.0) < 1e-6,
             qPrintable(QString::number(view->view().azimuth_deg)));
    QVERIFY2(std::abs(view->view().elevation_deg - 20.0) < 1e-6,
             qPrintable(QString::number(view->view().elevation_deg)));
  }

  void anotherMeshOpenedOverAProjectIsAnUntitledPainting() {
    const QString file = dir_.filePath("kept.suiboku");
    QVERIFY(w_->save_to(file));
    QFile before_file(file);
    QVERIFY(before_file.open(QIODevice::ReadOnly));
    const QByteArray before = before_file.readAll();
    MainWindow w;
    QVERIFY(w.open_path(file, true));
    w.mesh_job()->cancel();
    QVERIFY(extracted(w, [&] { return w.open_path(SUIBOKU_MODELS_DIR "/teapot.ply", true); }));
    // Save asks for a name: the project that was open is not written over.
    QVERIFY(w.document().file().empty());
    QVERIFY2(w.windowTitle().startsWith("untitled"), qPrintable(w.windowTitle()));
    QCOMPARE(w.document().project().mesh_path.filename().string(), std::string("teapot.ply"));
    QVERIFY(w.document().modified());
    QFile after_file(file);
    QVERIFY(after_file.open(QIODevice::ReadOnly));
    QVERIFY(after_file.readAll() == before);
    w.document().undo_stack()->setClean();
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
