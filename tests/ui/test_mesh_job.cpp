// The mesh of a reopened project, loaded in the background (ui/mesh_job.hpp): the mesh and its
// shaded view at the project's camera arrive on the UI thread; a slow load of a reopened project
// is abandoned when cancelled and when the window closes while it runs (its reader uses a
// fraction of the CPU a whole read takes).
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core.hpp>

#include "core/io/file_hash.hpp"
#include "core/pipeline/project.hpp"
#include "tests/support/cpu_time.hpp"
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
  double whole_read_cpu_s_ = 0;  // what reading the slow mesh to the end costs its reader

  // The reader's child used under half the CPU of a whole read since `before` (its CPU time
  // then): the read was abandoned, on a busy machine too.
  bool read_was_abandoned(double before) const {
    const double used = test::reaped_children_cpu_s() - before;
    qInfo("reader CPU %.3f s, a whole read %.3f s", used, whole_read_cpu_s_);
    return used < 0.5 * whole_read_cpu_s_;
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("SuibokuTest");
    QCoreApplication::setApplicationName("suiboku-test-mesh-job");
    const std::filesystem::path slow = test::write_slow_obj(dir_.path().toStdString());
    slow_project_ = project_over(dir_, slow);
    whole_read_cpu_s_ = test::full_read_cpu_s(slow);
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

  // Cancelled, the load kills its reader instead of waiting for it: the reader's CPU time stays
  // under half of a whole read's (CPU time: a loaded machine stretches wall time, not work).
  void cancellingASlowLoadOfAReopenedProjectAbandonsTheRead() {
    MainWindow w;
    QSignalSpy cancelled(w.mesh_job(), &MeshJob::cancelled);
    const double before = test::reaped_children_cpu_s();
    QVERIFY2(w.open_path(slow_project_, true), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.mesh_job()->running());
    QCOMPARE(w.document().strokes().strokes.size(), std::size_t{3});  // the painting is there
    QTest::qWait(30);  // the reader is under way (or about to be: then it never runs)
    QVERIFY(w.mesh_job()->running());
    w.mesh_job()->cancel();
    QVERIFY(cancelled.wait(60000));
    QVERIFY(read_was_abandoned(before));
    QVERIFY(!w.model_view()->has_mesh());
  }

  void closingTheWindowDuringAReopenLoadAbandonsTheRead() {
    auto w = std::make_unique<MainWindow>();
    w->show();
    const double before = test::reaped_children_cpu_s();
    QVERIFY(w->open_path(slow_project_, true));
    QVERIFY(w->mesh_job()->running());
    QTest::qWait(30);
    QVERIFY(w->close());  // nothing edited: no prompt
    w.reset();            // the load is cancelled and joined here
    QVERIFY(read_was_abandoned(before));
  }
};

QTEST_MAIN(MeshJobTest)
#include "test_mesh_job.moc"
