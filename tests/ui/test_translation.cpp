// The translations (ui/translation.hpp): the German one compiled into the application
// turns the menus, the tools, the undo history's names and the drawing's outcomes German; without
// it (or for a language Suiboku lacks) the English source text stays.
#include "ui/translation.hpp"

#include <QMenuBar>
#include <QStandardPaths>
#include <QTest>
#include <QUndoStack>

#include "ui/main_window.hpp"

using namespace suiboku;
using namespace suiboku::ui;

namespace {

QString first_menu_title(const MainWindow& w) {
  return w.menuBar()->actions().value(0) ? w.menuBar()->actions()[0]->text() : QString();
}

}  // namespace

class TranslationTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("SuibokuTest");
    QCoreApplication::setApplicationName("suiboku-test");
  }

  void englishWithoutATranslation() {
    const Translation none(QLocale(QLocale::Welsh));
    QVERIFY(!none.loaded());
    MainWindow w;
    QCOMPARE(first_menu_title(w), QString("&File"));
    QCOMPARE(w.tool_action(Tool::Merge)->text(), QString("Merge"));
  }

  void switchingToGermanChangesTheMenus() {
    auto german = std::make_unique<Translation>(QLocale(QLocale::German, QLocale::Germany));
    QVERIFY(german->loaded());
    {
      MainWindow w;
      QCOMPARE(first_menu_title(w), QString("&Datei"));
      QCOMPARE(w.tool_action(Tool::Merge)->text(), QString("Verbinden"));
      // An undo command's name.
      Document& doc = w.document();
      doc.push_edit(edit_insert(doc.strokes(), Polyline2D{{{10, 10}, {50, 10}}, false}));
      QCOMPARE(doc.undo_stack()->undoText(), QString("Einfügen"));
      doc.undo_stack()->setClean();
    }
    // The drawing worker's outcome.
    QCOMPARE(QCoreApplication::translate("suiboku::ui::RobotPanel", "paused after %1 of %2 strokes")
                 .arg(3)
                 .arg(9),
             QString("angehalten nach 3 von 9 Strichen"));
    german.reset();  // uninstalled: English again
    MainWindow w;
    QCOMPARE(first_menu_title(w), QString("&File"));
  }
};

QTEST_MAIN(TranslationTest)
#include "test_translation.moc"
