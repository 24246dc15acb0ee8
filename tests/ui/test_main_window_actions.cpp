// The main window's menus and tool bar (ui/main_window_actions.cpp): every standard key
// works (New, Open, Save, Save As, Close, Quit, Undo, Redo — Ctrl+Y too —, Delete on the selection,
// Zoom, Fit on Ctrl+0 and on a new mesh); tooltips give the shortcut; the View menu toggles every
// dock and resets the layout; Help lists the shortcuts; geometry and docks survive a restart;
// recent files are only files that opened; nothing moves under the mouse: the tool bar's buttons
// across an edit, the robot panel's across a Plan; the window fits 1000 × 640 and fills
// 2560 × 1440; the μ value beside its slider; readable ink style names; a status message when
// Ctrl+E has nothing to extract; every tool bar action has an icon.
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QIcon>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include "core/io/data_files.hpp"
#include "tests/ui/window_fixture.hpp"

using namespace suiboku;
using namespace suiboku::ui;
using namespace suiboku::ui::testing;

namespace {

QAction* action(QWidget* w, const char* name) {
  return w->findChild<QAction*>(name);
}

bool has_key(const QAction* a, const char* key) {
  return a && a->shortcuts().contains(QKeySequence(key));
}

QMap<QString, QRect> button_geometry(QWidget* root) {
  QMap<QString, QRect> out;
  for (QToolBar* bar : root->findChildren<QToolBar*>())
    for (QAction* a : bar->actions())
      if (QWidget* b = bar->widgetForAction(a))
        out[a->objectName() + a->text()] = QRect(b->mapTo(root, QPoint()), b->size());
  return out;
}

}  // namespace

class MainWindowActionsTest : public BunnyWindowTest {
  Q_OBJECT

  void press(const char* keys) {
    w_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    w_->canvas()->setFocus();
    QTest::keySequence(w_.get(), QKeySequence(keys));
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("SuibokuTest");
    QCoreApplication::setApplicationName("suiboku-test");
    QSettings().remove("files/recent");  // other tests' runs
    QVERIFY(open_bunny());
    // A previous run's layout must not leak in.
    for (QDockWidget* d : w_->findChildren<QDockWidget*>()) d->show();
  }

  // The calibration wizard's Finish: the robot panel takes the new file only when the user says
  // yes, and then plans with it.
  void aNewCalibrationIsOfferedToTheRobotPanel() {
    auto* field = w_->robot_panel()->findChild<QLineEdit*>("calibration");
    QVERIFY(field);
    const QString before = field->text();
    const QString path = QString::fromStdString(default_calibration_path());
    QStringList asked;
    bool answer = false;
    w_->set_ask_use_calibration([&](const QString& p) {
      asked << p;
      return answer;
    });
    w_->offer_calibration("/somewhere/new.json");
    QCOMPARE(asked, QStringList{"/somewhere/new.json"});
    QCOMPARE(field->text(), before);  // no: kept
    answer = true;
    w_->offer_calibration(path);
    QCOMPARE(field->text(), path);
    QVERIFY(w_->robot_panel()->plan());  // and it plans with it
  }

  void everyStandardActionHasItsKeysAndATooltipGivingThem() {
    QVERIFY(has_key(action(w_.get(), "new"), "Ctrl+N"));
    QVERIFY(has_key(action(w_.get(), "open"), "Ctrl+O"));
    QVERIFY(has_key(action(w_.get(), "save"), "Ctrl+S"));
    QVERIFY(has_key(action(w_.get(), "save_as"), "Ctrl+Shift+S"));
    QVERIFY(has_key(action(w_.get(), "close"), "Ctrl+W"));
    QVERIFY(has_key(action(w_.get(), "quit"), "Ctrl+Q"));
    QVERIFY(has_key(action(w_.get(), "undo"), "Ctrl+Z"));
    QVERIFY(has_key(action(w_.get(), "redo"), "Ctrl+Y"));
    QVERIFY(has_key(action(w_.get(), "redo"), "Ctrl+Shift+Z"));
    QVERIFY(has_key(action(w_.get(), "delete_selection"), "Del"));
    QVERIFY(has_key(action(w_.get(), "zoom_in"), "Ctrl++"));
    QVERIFY(has_key(action(w_.get(), "zoom_out"), "Ctrl+-"));
    QVERIFY(has_key(action(w_.get(), "fit"), "Ctrl+0"));
    for (const char* name : {"save_as", "undo", "redo", "extract", "tool_Pick", "fit"}) {
      const QAction* a = action(w_.get(), name);
      QVERIFY2(a->toolTip().contains(a->shortcut().toString(QKeySequence::NativeText)),
               qPrintable(QString(name) + ": " + a->toolTip()));
    }
    // No two actions share a key.
    QMap<QKeySequence, QString> seen;
    for (const QAction* a : w_->findChildren<QAction*>())
      for (const QKeySequence& k : a->shortcuts()) {
        QVERIFY2(!seen.contains(k) || seen[k] == a->objectName(),
                 qPrintable(k.toString() + ": " + seen[k] + " and " + a->objectName()));
        seen[k] = a->objectName();
      }
  }

  // Every tool bar action has an icon that draws (the theme's, else the bundled SVG), with its
  // fixed text beside it.
  void everyToolBarActionHasAnIcon() {
    const QList<QToolBar*> bars = w_->findChildren<QToolBar*>();
    QVERIFY(!bars.isEmpty());
    int actions = 0;
    for (QToolBar* bar : bars) {
      QCOMPARE(bar->toolButtonStyle(), Qt::ToolButtonTextBesideIcon);
      for (QAction* a : bar->actions()) {
        if (a->isSeparator() || !qobject_cast<QToolButton*>(bar->widgetForAction(a))) continue;
        ++actions;
        QVERIFY2(!a->icon().isNull(), qPrintable(a->objectName()));
        const QImage drawn = a->icon().pixmap(24, 24).toImage();
        QVERIFY2(!drawn.isNull(), qPrintable(a->objectName()));
        bool ink = false;
        for (int y = 0; y < drawn.height() && !ink; ++y)
          for (int x = 0; x < drawn.width() && !ink; ++x) ink = qAlpha(drawn.pixel(x, y)) > 0;
        QVERIFY2(ink, qPrintable(a->objectName() + ": its icon draws nothing"));
      }
    }
    QCOMPARE(actions, 9);  // six tools, Undo, Redo, Extract
    // The bundled fallbacks exist for every one, whatever the theme.
    for (const char* name :
         {"select", "pick", "delete", "merge", "insert", "extend", "undo", "redo", "extract"})
      QVERIFY2(!QIcon(QString(":/icons/%1.svg").arg(name)).pixmap(24, 24).isNull(), name);
  }

  void undoRedoKeepTheirTextAndTheToolBarDoesNotMove() {
    const QMap<QString, QRect> before = button_geometry(w_.get());
    const std::size_t picked = strokes().num_picked();
    use(Tool::Pick);
    std::optional<Eigen::Vector2f> at;
    for (const Stroke& s : strokes().strokes)
      if (s.picked && (at = clear_point(strokes(), s, 10))) break;
    QVERIFY(at);
    click(*at);
    QCOMPARE(strokes().num_picked(), picked - 1);
    QCOMPARE(action(w_.get(), "undo")->text(), QString("Undo"));
    QVERIFY2(action(w_.get(), "undo")->toolTip().startsWith("Undo ") &&
                 action(w_.get(), "undo")->toolTip().size() > QString("Undo (Ctrl+Z)").size(),
             qPrintable(action(w_.get(), "undo")->toolTip()));
    QCOMPARE(button_geometry(w_.get()), before);
    press("Ctrl+Z");
    QCOMPARE(strokes().num_picked(), picked);
    QCOMPARE(action(w_.get(), "redo")->text(), QString("Redo"));
    press("Ctrl+Y");
    QCOMPARE(strokes().num_picked(), picked - 1);
    press("Ctrl+Shift+Z");  // nothing left to redo
    QCOMPARE(strokes().num_picked(), picked - 1);
    press("Ctrl+Z");
    QCOMPARE(strokes().num_picked(), picked);
    QCOMPARE(button_geometry(w_.get()), before);
  }

  void theDeleteKeyDeletesTheSelection() {
    use(Tool::Select);
    const std::size_t n = strokes().strokes.size();
    press("Del");  // nothing selected: said so, nothing deleted
    QCOMPARE(strokes().strokes.size(), n);
    QVERIFY2(w_->statusBar()->currentMessage().contains("Nothing selected"),
             qPrintable(w_->statusBar()->currentMessage()));
    std::optional<Eigen::Vector2f> at;
    std::uint64_t id = 0;
    for (const Stroke& s : strokes().strokes)
      if ((at = clear_point(strokes(), s, 10))) {
        id = s.id;
        break;
      }
    QVERIFY(at);
    click(*at);
    QCOMPARE(w_->canvas()->selection(), std::set<std::uint64_t>{id});
    press("Del");
    QCOMPARE(strokes().strokes.size(), n - 1);
    QVERIFY(!find(strokes(), id));
    press("Ctrl+Z");
    QCOMPARE(strokes().strokes.size(), n);
    use(Tool::Pick);
  }

  void zoomKeysAndFit() {
    QCOMPARE(w_->canvas()->zoom(), 1.0);
    press("Ctrl++");
    QVERIFY(w_->canvas()->zoom() > 1.0);
    press("Ctrl+-");
    press("Ctrl+-");
    QVERIFY(w_->canvas()->zoom() < 1.0);
    press("Ctrl+0");
    QCOMPARE(w_->canvas()->zoom(), 1.0);
  }

  void theRobotPanelsButtonsStayPutAcrossAPlan() {
    RobotPanel* r = w_->robot_panel();
    QList<QPushButton*> buttons = r->findChildren<QPushButton*>();
    QVERIFY(buttons.size() >= 5);
    const auto geometry = [&] {
      QList<QRect> g;
      for (QPushButton* b : buttons) g << QRect(b->mapTo(w_.get(), QPoint()), b->size());
      return g;
    };
    const QList<QRect> before = geometry();
    QVERIFY(r->plan());
    QApplication::processEvents();
    const auto* summary = r->findChild<QLabel*>("summary");
    QVERIFY(summary->text().contains("strokes"));
    QCOMPARE(geometry(), before);
    QCOMPARE(button_geometry(w_.get()).size(), button_geometry(w_.get()).size());
  }

  void theViewMenuTogglesEveryDockAndResetsTheLayout() {
    const QList<QDockWidget*> docks = w_->findChildren<QDockWidget*>();
    QCOMPARE(docks.size(), 4);
    for (QDockWidget* d : docks) {
      QAction* toggle = action(w_.get(), qPrintable("show_" + d->objectName()));
      QVERIFY2(toggle, qPrintable(d->objectName()));
      QVERIFY(d->isVisible());
      toggle->trigger();
      QVERIFY(!d->isVisible());
    }
    action(w_.get(), "reset_layout")->trigger();
    for (QDockWidget* d : docks) QVERIFY(d->isVisible());
  }

  void helpListsEveryShortcut() {
    std::unique_ptr<QDialog> d(w_->shortcuts_dialog());
    const auto* table = d->findChild<QTableWidget*>("shortcuts_table");
    QStringList rows;
    for (int i = 0; i < table->rowCount(); ++i)
      rows << table->item(i, 0)->text() + " = " + table->item(i, 1)->text();
    const QString all = rows.join("\n");
    for (const char* want : {"Save as = Ctrl+Shift+S", "Redo = Ctrl+Y", "Fit = Ctrl+0",
                             "Extend = E", "Extract = Ctrl+E"})
      QVERIFY2(all.contains(want), qPrintable(want + QString(" not in\n") + all));
    QVERIFY(action(w_.get(), "user_guide"));
  }

  void theStylePanelShowsMuAndReadableInkNames() {
    const auto* mu = w_->style_panel()->findChild<QLabel*>("mu_value");
    QVERIFY(mu);
    QCOMPARE(mu->text().toDouble(),
             static_cast<double>(w_->document().project().options.vectorize.mu));
    const auto* ink = w_->style_panel()->findChild<QComboBox*>("ink");
    for (int i = 0; i < ink->count(); ++i)
      QVERIFY2(!ink->itemText(i).contains('-') && ink->itemText(i).contains(' '),
               qPrintable(ink->itemText(i)));
  }

  void fitsASmallScreenAndFillsALargeOne() {
    QVERIFY2(w_->minimumSizeHint().width() <= 1000 && w_->minimumSizeHint().height() <= 640,
             qPrintable(QString("%1 x %2")
                            .arg(w_->minimumSizeHint().width())
                            .arg(w_->minimumSizeHint().height())));
    for (const QSize size : {QSize(1000, 640), QSize(2560, 1440)}) {
      w_->resize(size);
      QTest::qWait(50);
      QCOMPARE(w_->size(), size);
      for (QWidget* c : {static_cast<QWidget*>(w_->canvas()), static_cast<QWidget*>(w_->preview())})
        QVERIFY(c->isVisible() && c->width() >= 200 && c->height() >= 200);
      for (QPushButton* b : w_->robot_panel()->findChildren<QPushButton*>())
        QVERIFY2(b->isVisible() && b->width() > 0, qPrintable(b->text()));
    }
    // At 2560 × 1440 the canvas has grown with the window.
    QVERIFY(w_->canvas()->height() > 900);
    w_->resize(1500, 900);
  }

  // From 1500 × 900 to 2560 × 1440 every dock keeps its share of the window (its width
  // and height scale with it), and the canvases fill their panes keeping the image's aspect.
  void docksAndCanvasesGrowWithTheWindow() {
    action(w_.get(), "reset_layout")->trigger();
    w_->resize(1500, 900);
    QTest::qWait(50);
    QMap<QString, QSize> before;
    for (QDockWidget* d : w_->findChildren<QDockWidget*>())
      if (d->isVisible()) before[d->objectName()] = d->size();
    QCOMPARE(before.size(), 4);
    w_->resize(2560, 1440);
    QTest::qWait(50);
    const double kx = 2560.0 / 1500.0, ky = 1440.0 / 900.0;
    for (QDockWidget* d : w_->findChildren<QDockWidget*>()) {
      const QSize b = before[d->objectName()];
      const QString why = QString("%1: %2 x %3 -> %4 x %5")
                              .arg(d->objectName())
                              .arg(b.width())
                              .arg(b.height())
                              .arg(d->width())
                              .arg(d->height());
      QVERIFY2(std::abs(d->width() / (b.width() * kx) - 1.0) < 0.15, qPrintable(why));
      QVERIFY2(std::abs(d->height() / (b.height() * ky) - 1.0) < 0.15, qPrintable(why));
    }
    // The canvas and the preview share the centre, and each draws its image as large as its
    // pane allows with the image's aspect (touching two opposite sides, centred).
    const QWidget* centre = w_->centralWidget();
    QVERIFY(w_->canvas()->height() >= centre->height() - 4);
    QVERIFY(w_->canvas()->width() + w_->preview()->width() >= centre->width() - 12);
    const Camera& c = w_->document().project().camera;
    const QPointF tl = w_->canvas()->to_widget({0, 0});
    const QPointF br =
        w_->canvas()->to_widget({static_cast<float>(c.width), static_cast<float>(c.height)});
    QVERIFY(std::abs((br.x() - tl.x()) / (br.y() - tl.y()) - double(c.width) / c.height) < 0.01);
    const bool fills_width = std::abs(br.x() - tl.x() - w_->canvas()->width()) < 1.0;
    const bool fills_height = std::abs(br.y() - tl.y() - w_->canvas()->height()) < 1.0;
    QVERIFY(fills_width || fills_height);
    // The preview: the painting's bounding box on its grey background.
    const QImage shown = w_->preview()->grab().toImage();
    const QRgb background = shown.pixel(0, 0);
    QRect painted;
    for (int y = 0; y < shown.height(); ++y)
      for (int x = 0; x < shown.width(); ++x)
        if (shown.pixel(x, y) != background) painted |= QRect(x, y, 1, 1);
    const QSize image = w_->preview()->image().size();
    QVERIFY(!image.isEmpty());
    QVERIFY2(std::abs(double(painted.width()) / painted.height() -
                      double(image.width()) / image.height()) < 0.02,
             qPrintable(QString("%1 x %2").arg(painted.width()).arg(painted.height())));
    QVERIFY(painted.width() >= shown.width() - 2 || painted.height() >= shown.height() - 2);
    w_->resize(1500, 900);
  }

  void recentFilesAreFilesThatOpened() {
    const QStringList recent = w_->recent_files();
    QVERIFY2(!recent.isEmpty() && recent.front().endsWith("bunny.ply"),
             qPrintable(recent.join(",")));
    MainWindow other;
    QSignalSpy failed(other.extract_job(), &ExtractJob::failed);
    const QString missing = dir_.filePath("missing.ply");
    other.open_path(missing, true);
    QVERIFY(failed.wait(60000));
    QVERIFY(!other.recent_files().contains(missing));
    for (const QString& p : other.recent_files()) QVERIFY(!p.endsWith(".autosave"));
  }

  // A file opened by a relative path (`suiboku bunny.suiboku`) is remembered by its absolute
  // path, so the entry opens from whatever folder the next session starts in.
  void recentFilesAreStoredAbsolute() {
    const QString file = dir_.filePath("relative.suiboku");
    QVERIFY(w_->save_to(file));
    const QString cwd = QDir::currentPath();
    QVERIFY(QDir::setCurrent(dir_.path()));
    MainWindow other;
    const bool opened = other.open_path("relative.suiboku", true);
    QVERIFY(QDir::setCurrent(cwd));
    QVERIFY(opened);
    const QStringList recent = other.recent_files();
    QVERIFY(!recent.isEmpty());
    QCOMPARE(recent.front(), QFileInfo(file).absoluteFilePath());
    QVERIFY(QDir::isAbsolutePath(recent.front()));
    other.mesh_job()->cancel();
  }

  void ctrlENewAndCloseOnAnEmptyOrCleanWindow() {
    MainWindow other;
    other.show();
    QVERIFY(QTest::qWaitForWindowExposed(&other));
    other.extract();
    QVERIFY2(other.statusBar()->currentMessage().contains("open a mesh"),
             qPrintable(other.statusBar()->currentMessage()));
    // New on the (clean, saved) bunny: an empty untitled painting, zoom fitted.
    const QString file = dir_.filePath("saved.suiboku");
    QVERIFY(w_->save_to(file));
    w_->canvas()->zoom_by(2.0);
    QVERIFY(other.open_path(file, true));
    other.canvas()->zoom_by(2.0);
    action(&other, "new")->trigger();
    QVERIFY(other.document().strokes().strokes.empty());
    QVERIFY(other.document().file().empty());
    QCOMPARE(other.canvas()->zoom(), 1.0);
    other.mesh_job()->cancel();
    // A new mesh is fitted too.
    QSignalSpy done(w_->extract_job(), &ExtractJob::done);
    QVERIFY(w_->open_path(SUIBOKU_MODELS_DIR "/teapot.ply", true));
    QCOMPARE(w_->canvas()->zoom(), 1.0);
    QVERIFY(done.wait(180000));
  }

  void geometryAndDocksSurviveARestart() {
    {
      MainWindow a;
      a.show();
      QVERIFY(QTest::qWaitForWindowExposed(&a));
      a.resize(1111, 677);
      a.findChild<QDockWidget*>("history_dock")->hide();
      QVERIFY(a.close());
    }
    MainWindow b;
    b.show();
    QVERIFY(QTest::qWaitForWindowExposed(&b));
    QCOMPARE(b.size(), QSize(1111, 677));
    QVERIFY(!b.findChild<QDockWidget*>("history_dock")->isVisible());
    QVERIFY(b.findChild<QDockWidget*>("robot_dock")->isVisible());
    action(&b, "reset_layout")->trigger();
    QVERIFY(b.findChild<QDockWidget*>("history_dock")->isVisible());
    QVERIFY(b.close());
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(MainWindowActionsTest)
#include "test_main_window_actions.moc"
