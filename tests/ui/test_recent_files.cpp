// The recent files (ui/recent_files.hpp): newest first, at most eight, stored absolute, never an
// autosave; the menu lists them, and one that no longer opens leaves the list.
#include <QDir>
#include <QMenu>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

#include "ui/recent_files.hpp"

using namespace suiboku::ui;

class RecentFilesTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("SuibokuTest");
    QCoreApplication::setApplicationName("suiboku-recent-files-test");
    QSettings().remove("files/recent");
  }

  void theNewestComesFirstOnceAndAbsolute() {
    QMenu menu;
    RecentFiles recent(&menu, [](const QString&) { return true; });
    QVERIFY(!menu.isEnabled());  // nothing yet
    recent.add("a.suiboku");
    recent.add("/abs/b.ply");
    recent.add("a.suiboku");  // again: moves to the front, not listed twice
    const QString a = QDir::current().absoluteFilePath("a.suiboku");
    QCOMPARE(RecentFiles::list(), (QStringList{a, "/abs/b.ply"}));
    QCOMPARE(menu.actions().size(), 2);
    QCOMPARE(menu.actions()[0]->text(), QString("a.suiboku"));
    QCOMPARE(menu.actions()[0]->toolTip(), a);
    QVERIFY(menu.isEnabled());
  }

  void atMostEightAndNeverAnAutosave() {
    QMenu menu;
    RecentFiles recent(&menu, [](const QString&) { return true; });
    for (int i = 0; i < 10; ++i) recent.add(QString("/p/%1.suiboku").arg(i));
    recent.add("/p/x.suiboku.autosave");
    const QStringList l = RecentFiles::list();
    QCOMPARE(l.size(), 8);
    QCOMPARE(l.front(), QString("/p/9.suiboku"));
    QCOMPARE(l.back(), QString("/p/2.suiboku"));
  }

  void aFileThatNoLongerOpensLeavesTheList() {
    QMenu menu;
    QStringList asked;
    RecentFiles recent(&menu, [&](const QString& p) {
      asked << p;
      return false;
    });
    recent.add("/gone/a.suiboku");
    recent.add("/here/b.suiboku");
    menu.actions()[1]->trigger();  // a.suiboku, which fails to open
    QCOMPARE(asked, QStringList{"/gone/a.suiboku"});
    QCOMPARE(RecentFiles::list(), QStringList{"/here/b.suiboku"});
    QCOMPARE(menu.actions().size(), 1);
    recent.remove("/here/b.suiboku");
    QVERIFY(RecentFiles::list().isEmpty());
    QVERIFY(!menu.isEnabled());
  }
};

QTEST_MAIN(RecentFilesTest)
#include "test_recent_files.moc"
