// The data-loss paths in the editor (QtTest, offscreen): Extract over edits is one undo
// step that restores them exactly; the unsaved-changes prompt defaults to Cancel, on closing and
// on opening a project over edits; a slow mesh load is abandoned when cancelled and when the
// window closes while it runs (its reader uses a fraction of the CPU a whole read takes).
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <fstream>
#include <optional>

#include "core/io/file_hash.hpp"
#include "core/strokes/stroke_edits.hpp"
#include "tests/support/cpu_time.hpp"
#include "tests/support/mesh_files.hpp"
#include "tests/support/strokes.hpp"
#include "ui/main_window.hpp"

using namespace suiboku;
using namespace suiboku::ui;

namespace {

QString slow_mesh(const QTemporaryDir& dir) {
  return QString::fromStdString(test::write_slow_obj(dir.path().toStdString()).string());
}

// Answers the next modal prompt with `key` (Return: its default) or a click on `button`, and
// records whether Cancel was its default.
void answer_prompt(bool& saw_cancel_default, std::optional<QMessageBox::StandardButton> button) {
  QTimer::singleShot(100, [&saw_cancel_default, button] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    QVERIFY(box != nullptr);
    QCOMPARE(box->objectName(), QString("unsaved_changes"));
    saw_cancel_default = box->defaultButton() == box->button(QMessageBox::Cancel);
    if (button)
      box->button(*button)->click();
    else
      QTest::keyClick(box, Qt::Key_Return);
  });
}

}  // namespace

class ExtractCommandTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("SuibokuTest");
    QCoreApplication::setApplicationName("suiboku-test-extract");
  }

  void extractOverEditsIsOneStepThatUndoRestoresExactly() {
    Document doc;
    doc.set_extraction(test::wavy_painting(InkStyle::NoutanThick, 4));
    doc.push_edit(edit_delete(doc.strokes(), {doc.strokes().strokes[1].id}));
    doc.push_edit(edit_set_picked(doc.strokes(), {doc.strokes().strokes[0].id}, false));
    const Project edited = doc.project();
    const int steps = doc.undo_stack()->count();

    doc.set_extraction(test::wavy_painting(InkStyle::Kasure, 6));
    QCOMPARE(doc.strokes().strokes.size(), std::size_t{6});
    QCOMPARE(doc.undo_stack()->count(), steps + 1);  // one step, the edits kept below it
    doc.undo_stack()->undo();
    QVERIFY(doc.strokes() == edited.strokes);
    QCOMPARE(doc.project().camera.width, edited.camera.width);
    doc.undo_stack()->undo();  // and the edit before it is still there to undo
    QVERIFY(doc.strokes() != edited.strokes);
    doc.undo_stack()->redo();
    doc.undo_stack()->redo();
    QCOMPARE(doc.strokes().strokes.size(), std::size_t{6});
  }

  void theUnsavedChangesPromptDefaultsToCancelAndKeepsTheWindow() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.document().set_extraction(test::wavy_painting(InkStyle::NoutanThick, 2));
    QVERIFY(w.document().modified());
    bool saw_cancel_default = false;
    QTimer::singleShot(100, [&] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      QVERIFY(box != nullptr);
      saw_cancel_default = box->defaultButton() == box->button(QMessageBox::Cancel);
      QVERIFY(box->button(QMessageBox::Save) != nullptr);
      QVERIFY(box->button(QMessageBox::Discard) != nullptr);
      QTest::keyClick(box, Qt::Key_Return);  // what Ctrl+Q, Enter does
    });
    QVERIFY(!w.close());
    QVERIFY(saw_cancel_default);
    QVERIFY(w.isVisible());
    QVERIFY(w.document().modified());
  }

  void openingAProjectOverUnsavedEditsAsksFirst() {
    // A project on disk (three strokes over a one-triangle mesh).
    std::ofstream(dir_.filePath("tri.obj").toStdString()) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    Extraction other = test::wavy_painting(InkStyle::Kasure, 3);
    other.project.mesh_path = dir_.filePath("tri.obj").toStdString();
    other.project.mesh_sha256 = sha256_file(other.project.mesh_path);
    other.project.orbit = OrbitView{};
    for (const Stroke& s : other.project.strokes.strokes)  // wavy_strokes leaves next_id alone
      other.project.strokes.next_id = std::max(other.project.strokes.next_id, s.id + 1);
    const QString file = dir_.filePath("other.suiboku");
    save_project(file.toStdString(), other.project);

    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.document().set_extraction(test::wavy_painting(InkStyle::NoutanThick, 5));
    w.document().push_edit(
        edit_delete(w.document().strokes(), {w.document().strokes().strokes[0].id}));
    const StrokeSet edited = w.document().strokes();
    // Enter: Cancel, the default — nothing is opened, the edits and their history stay.
    bool saw_cancel_default = false;
    answer_prompt(saw_cancel_default, std::nullopt);
    QVERIFY(!w.open_path(file, true));
    QVERIFY(saw_cancel_default);
    QVERIFY(w.document().strokes() == edited);
    QVERIFY(w.document().modified());
    QCOMPARE(w.document().undo_stack()->count(), 2);
    // Discard: the project opens.
    answer_prompt(saw_cancel_default, QMessageBox::Discard);
    QVERIFY(w.open_path(file, true));
    QCOMPARE(w.document().strokes().strokes.size(), std::size_t{3});
    QVERIFY(!w.document().modified());
    // Nothing unsaved: no prompt at all (a prompt would block here).
    QVERIFY(w.open_path(file, true));
    w.mesh_job()->cancel();
  }

  // A cancelled load kills its reader instead of waiting for it: the reader's CPU time stays
  // under half of what a whole read of the file takes. CPU time, not wall time: a loaded
  // machine stretches both the read and the cancel, but not the work the reader did.
  void cancellingASlowLoadAbandonsTheRead() {
    const QString mesh = slow_mesh(dir_);
    const double whole = test::full_read_cpu_s(mesh.toStdString());
    MainWindow w;
    QSignalSpy cancelled(w.extract_job(), &ExtractJob::cancelled);
    const double before = test::reaped_children_cpu_s();
    QVERIFY(w.open_path(mesh, true));
    QVERIFY(w.extract_job()->running());
    QTest::qWait(30);  // the reader is under way (or about to be: then it never runs)
    w.extract_job()->cancel();
    QVERIFY(cancelled.wait(60000));
    const double used = test::reaped_children_cpu_s() - before;
    qInfo("reader CPU %.3f s, a whole read %.3f s", used, whole);
    QVERIFY2(
        used < 0.5 * whole,
        qPrintable(QString("reader used %1 s of CPU, a whole read %2 s").arg(used).arg(whole)));
  }

  void closingTheWindowDuringALoadAbandonsTheRead() {
    const QString mesh = slow_mesh(dir_);
    const double whole = test::full_read_cpu_s(mesh.toStdString());
    auto w = std::make_unique<MainWindow>();
    w->show();
    const double before = test::reaped_children_cpu_s();
    QVERIFY(w->open_path(mesh, true));
    QVERIFY(w->extract_job()->running());
    QTest::qWait(30);
    QVERIFY(w->close());  // nothing to save yet: no prompt
    w.reset();            // the job is cancelled and joined here
    const double used = test::reaped_children_cpu_s() - before;
    qInfo("reader CPU %.3f s, a whole read %.3f s", used, whole);
    QVERIFY2(
        used < 0.5 * whole,
        qPrintable(QString("reader used %1 s of CPU, a whole read %2 s").arg(used).arg(whole)));
  }
};

QTEST_MAIN(ExtractCommandTest)
#include "test_extract_command.moc"
