// The mesh of a reopened project, loaded in the background (ui/mesh_job.hpp): the mesh and its
// shaded view at the project's camera arrive on the UI thread; a slow load of a reopened project
// is cancelled within a second, and the window closes within two while it runs (issue 16).
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core.hpp>

#include "core/io/file_hash.hpp"
#include "core/pipeline/project.hpp"
#include "tests/support/mesh_files.hpp"
#include "tests/support/strokes.hpp"
#include "ui/main_window.hpp"

using namespace suiboku;
using namespace suiboku::ui;

namespace {

// A project of test strokes over `mesh`, saved in `dir`.
QString project_over(const QTemporaryDir& dir, const std::filesystem::path& mesh) {
  Project p;
  p.mesh_path = mesh;
  p.mesh_sha256 = sha256_file(mesh);
  p.orbit = OrbitView{};
  p.camera.width = p.camera.height = 1024;
  p.strokes = test::wavy_strokes(InkStyle::NoutanThick, 3);
  for (const Stroke& s : p.strokes.strokes)  // wavy_strokes leaves next_id alone
    p.strokes.next_id = std::max(p.strokes.next_id, s.id + 1);
  const QString file = dir.filePath("slow.suiboku");
  save_project(file.toStdString(), p);
  return file;
}

}  // namespace

class MeshJobTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QString slow_project_;

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("SuibokuTest");
    QCoreApplication::setApplicationName("suiboku-test-mesh-job");
    slow_project_ = project_over(dir_, test::write_slow_obj(dir_.path().toStdString()));
  }

  void loadsTheMeshAndItsShadedViewAtTheCamera() {
    MeshJob job;
    QSignalSpy loaded(&job, &MeshJob::loaded);
    Camera camera;
    camera.width = 320;
    camera.height = 200;
    camera.focal_px = 400;
    camera.principal_px = {160, 100};
    job.start(SUIBOKU_MODELS_DIR "/teapot.ply", camera);
    QVERIFY(loaded.wait(60000));
    const auto m = loaded[0][0].value<std::shared_ptr<LoadedMesh>>();
    QVERIFY(m && m->mesh);
    QVERIFY(m->mesh->F.rows() > 100);
    QCOMPARE(m->shaded.cols, 320);
    QCOMPARE(m->shaded.rows, 200);
  }

  void aFailedLoadIsReportedNamingTheFile() {
    MeshJob job;
    QSignalSpy failed(&job, &MeshJob::failed);
    job.start(dir_.filePath("no_such.ply").toStdString(), Camera{});
    QVERIFY(failed.wait(30000));
    QVERIFY2(failed[0][0].toString().contains("no_such.ply"), qPrintable(failed[0][0].toString()));
  }

  void cancellingASlowLoadOfAReopenedProjectReturnsWithinASecond() {
    MainWindow w;
    QSignalSpy cancelled(w.mesh_job(), &MeshJob::cancelled);
    QVERIFY2(w.open_path(slow_project_, true), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.mesh_job()->running());
    QCOMPARE(w.document().strokes().strokes.size(), std::size_t{3});  // the painting is there
    QTest::qWait(300);                                                // inside the reader by now
    QVERIFY(w.mesh_job()->running());
    QElapsedTimer t;
    t.start();
    w.mesh_job()->cancel();
    QVERIFY(cancelled.wait(5000));
    QVERIFY2(t.elapsed() < 1000, qPrintable(QString::number(t.elapsed()) + " ms"));
    QVERIFY(!w.model_view()->has_mesh());
  }

  void theWindowClosesWithinTwoSecondsDuringAReopenLoad() {
    auto w = std::make_unique<MainWindow>();
    w->show();
    QVERIFY(w->open_path(slow_project_, true));
    QVERIFY(w->mesh_job()->running());
    QTest::qWait(300);
    QElapsedTimer t;
    t.start();
    QVERIFY(w->close());  // nothing edited: no prompt
    w.reset();            // the load is cancelled and joined here
    QVERIFY2(t.elapsed() < 2000, qPrintable(QString::number(t.elapsed()) + " ms"));
  }
};

QTEST_MAIN(MeshJobTest)
#include "test_mesh_job.moc"
