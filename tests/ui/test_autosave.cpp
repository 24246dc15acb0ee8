// Autosave (ui/autosave.hpp): a modified painting with strokes is written beside its project
// (an untitled one in the data folder) and named pending until the session ends cleanly; an
// unmodified one is not written; a discarded one leaves no file.
#include <QFileInfo>
#include <QStandardPaths>
#include <QTest>
#include <QWidget>

#include "core/strokes/stroke_edits.hpp"
#include "tests/support/strokes.hpp"
#include "tests/support/temp_dir.hpp"
#include "ui/autosave.hpp"

using namespace suiboku;
using namespace suiboku::ui;

class AutosaveTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("SuibokuTest");
    QCoreApplication::setApplicationName("suiboku-autosave-test");
    Autosave::recovered();  // another run's
  }

  void anUntitledPaintingAutosavesInTheDataFolder() {
    Document doc;
    QWidget window;
    Autosave a(doc, &window);
    QCOMPARE(a.path(), Autosave::untitled_path());
    QVERIFY(a.path().startsWith(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)));
    a.write_now();  // nothing to save yet
    QVERIFY(Autosave::pending().isEmpty());
    doc.set_extraction(test::wavy_painting(InkStyle::NoutanThick, 3));
    QVERIFY(doc.modified());
    a.write_now();
    QCOMPARE(Autosave::pending(), a.path());
    QVERIFY(QFileInfo::exists(a.path()));
    a.end_session();  // a clean exit
    QVERIFY(Autosave::pending().isEmpty());
    QVERIFY(!QFileInfo::exists(a.path()));
  }

  void aSavedProjectAutosavesBesideItselfOnlyOnceModified() {
    test::TempDir dir;
    const std::filesystem::path file = dir.path() / "p.suiboku";
    Document doc;
    QWidget window;
    Autosave a(doc, &window);
    doc.set_extraction(test::wavy_painting(InkStyle::NoutanThick, 3));
    doc.save(file);
    QCOMPARE(a.path(), QString::fromStdString(file.string()) + ".autosave");
    a.write_now();  // saved, so unmodified: nothing written
    QVERIFY(!QFileInfo::exists(a.path()));
    doc.push_edit(edit_delete(doc.strokes(), {1}));
    a.write_now();
    QVERIFY(QFileInfo::exists(a.path()));
    // What was autosaved is the edited painting, as saving it would write it.
    const std::string autosaved = test::read_text(a.path().toStdString());
    a.discard();
    QVERIFY(!QFileInfo::exists(a.path()));
    doc.save(dir.file("edited.suiboku"));
    QVERIFY(autosaved == test::read_text(dir.file("edited.suiboku")));
    QVERIFY(autosaved != test::read_text(file));
  }
};

QTEST_MAIN(AutosaveTest)
#include "test_autosave.moc"
