// The main window's menus and tool bar (ui/main_window.hpp): File, Edit, View, Tools and Help,
// with the platform's standard keys (QKeySequence::StandardKey, and the usual extra where the
// platform's theme has none: Ctrl+Shift+S, Ctrl+Y), tooltips that give the shortcut, Undo and
// Redo with fixed text (what they undo goes to their tooltips, so the tool bar never moves).
#include <QApplication>
#include <QDesktopServices>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QIcon>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QToolBar>
#include <QUrl>
#include <QVBoxLayout>

#include "core/io/data_files.hpp"
#include "ui/calibration_wizard.hpp"
#include "ui/failure_report.hpp"
#include "ui/main_window.hpp"

namespace suiboku::ui {
namespace {

const char* const kMeshFilter =
    QT_TRANSLATE_NOOP("suiboku::ui::MainWindow", "Meshes (*.ply *.obj *.off *.stl *.gltf *.glb)");
const char* const kProjectFilter =
    QT_TRANSLATE_NOOP("suiboku::ui::MainWindow", "Suiboku (*.suiboku)");

// The platform's keys for a standard action, then `extra` ones it lacks.
QList<QKeySequence> keys(QKeySequence::StandardKey key, const QList<QKeySequence>& extra = {}) {
  QList<QKeySequence> out = QKeySequence::keyBindings(key);
  for (const QKeySequence& k : extra)
    if (!out.contains(k)) out.append(k);
  return out;
}

// "Save as" for a menu's "Save &as…".
QString plain_text(const QAction* a) {
  QString t = a->text();
  t.remove('&');
  if (t.endsWith(QChar(0x2026))) t.chop(1);
  return t;
}

// The desktop theme's icon `theme` (a freedesktop name), else the bundled :/icons/NAME.svg
// (resources/icons).
QIcon themed_icon(const char* theme, const QString& name) {
  return QIcon::fromTheme(QString::fromLatin1(theme), QIcon(":/icons/" + name + ".svg"));
}

}  // namespace

QString MainWindow::with_shortcut(const QString& tip, const QAction* a) {
  if (a->shortcut().isEmpty()) return tip;
  return tip + " (" + a->shortcut().toString(QKeySequence::NativeText) + ")";
}

void MainWindow::build_actions() {
  build_file_menu();
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QUndoStack* stack = doc_.undo_stack();
  QAction* undo = edit->addAction(tr("Undo"), stack, &QUndoStack::undo);
  undo->setObjectName("undo");
  undo->setShortcuts(keys(QKeySequence::Undo));
  QAction* redo = edit->addAction(tr("Redo"), stack, &QUndoStack::redo);
  redo->setObjectName("redo");
  redo->setShortcuts(keys(QKeySequence::Redo, {QKeySequence("Ctrl+Y")}));
  // Fixed text; what is undone or redone is told by the tooltip and the status tip.
  const auto follow = [this](QAction* a, const QString& verb, const QString& what) {
    const QString tip = what.isEmpty() ? verb : tr("%1 %2").arg(verb, what);
    a->setToolTip(with_shortcut(tip, a));
    a->setStatusTip(tip);
  };
  connect(stack, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
  connect(stack, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
  connect(stack, &QUndoStack::undoTextChanged, this,
          [=, this](const QString& t) { follow(undo, tr("Undo"), t); });
  connect(stack, &QUndoStack::redoTextChanged, this,
          [=, this](const QString& t) { follow(redo, tr("Redo"), t); });
  undo->setEnabled(stack->canUndo());
  redo->setEnabled(stack->canRedo());
  follow(undo, tr("Undo"), stack->undoText());
  follow(redo, tr("Redo"), stack->redoText());
  edit->addSeparator();
  QAction* del =
      edit->addAction(tr("&Delete selected strokes"), this, &MainWindow::delete_selection);
  del->setObjectName("delete_selection");
  del->setShortcuts(keys(QKeySequence::Delete));
  undo->setIcon(themed_icon("edit-undo", "undo"));
  redo->setIcon(themed_icon("edit-redo", "redo"));
  QAction* extract_action = edit->addAction(tr("E&xtract"), this, &MainWindow::extract);
  extract_action->setIcon(themed_icon("system-run", "extract"));
  extract_action->setObjectName("extract");
  extract_action->setShortcut(QKeySequence("Ctrl+E"));
  build_tool_bar({undo, redo, extract_action});
  build_view_menu();
  QMenu* robot = menuBar()->addMenu(tr("&Robot"));  // Calibrate…: ui/calibration_wizard.hpp
  QAction* calibrate = robot->addAction(tr("&Calibrate…"), this, [this] {
    guarded(this, tr("Calibrate"), [this] {
      CalibrationWizard wizard(default_calibration_path(), this);
      connect(&wizard, &CalibrationWizard::saved, this, &MainWindow::offer_calibration);
      wizard.exec();
    });
  });
  calibrate->setObjectName("calibrate");
  build_help_menu();
  for (QAction* a : findChildren<QAction*>())
    if (a != undo && a != redo) a->setToolTip(with_shortcut(plain_text(a), a));
}

void MainWindow::build_file_menu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* new_action = file->addAction(tr("&New"), this, &MainWindow::close_painting);
  new_action->setObjectName("new");
  new_action->setShortcuts(keys(QKeySequence::New));
  QAction* open_mesh = file->addAction(tr("Open &mesh…"), this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open mesh"), {}, tr(kMeshFilter));
    if (!p.isEmpty()) open_path(p);
  });
  open_mesh->setObjectName("open_mesh");
  open_mesh->setShortcut(QKeySequence("Ctrl+Shift+O"));
  QAction* open = file->addAction(tr("&Open project…"), this, [this] {
    const QString p =
        QFileDialog::getOpenFileName(this, tr("Open project"), {}, tr(kProjectFilter));
    if (!p.isEmpty()) open_path(p);
  });
  open->setObjectName("open");
  open->setShortcuts(keys(QKeySequence::Open));
  recent_ = std::make_unique<RecentFiles>(file->addMenu(tr("Open &recent")),
                                          [this](const QString& p) { return open_path(p); });
  QAction* save = file->addAction(tr("&Save"), this, [this] {
    if (doc_.file().empty())
      save_as();
    else
      save_to(QString::fromStdString(doc_.file().string()));
  });
  save->setObjectName("save");
  save->setShortcuts(keys(QKeySequence::Save));
  QAction* save_as_action = file->addAction(tr("Save &as…"), this, &MainWindow::save_as);
  save_as_action->setObjectName("save_as");
  save_as_action->setShortcuts(keys(QKeySequence::SaveAs, {QKeySequence("Ctrl+Shift+S")}));
  file->addAction(tr("Export &PNG…"), this, [this] { export_asked("png"); });
  file->addAction(tr("Export &SVG…"), this, [this] { export_asked("svg"); });
  file->addSeparator();
  QAction* close_action = file->addAction(tr("&Close"), this, &MainWindow::close_painting);
  close_action->setObjectName("close");
  close_action->setShortcuts(keys(QKeySequence::Close, {QKeySequence("Ctrl+W")}));
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setObjectName("quit");
  quit->setShortcuts(keys(QKeySequence::Quit, {QKeySequence("Ctrl+Q")}));
}

// The tools (one checkable action each, in a group), the edit actions, the layer shown.
void MainWindow::build_tool_bar(const QList<QAction*>& edit_actions) {
  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("tools");
  tools_ = new QActionGroup(this);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);  // fixed texts: the bar stays put
  const struct {
    Tool tool;
    const char* name;
    const char* key;
    const char* theme;  // the freedesktop icon, else resources/icons/<name in lower case>.svg
  } tools[] = {{Tool::Select, QT_TR_NOOP("Select"), "S", "edit-select"},
               {Tool::Pick, QT_TR_NOOP("Pick"), "P", "checkbox"},
               {Tool::Delete, QT_TR_NOOP("Delete"), "D", "edit-delete"},
               {Tool::Merge, QT_TR_NOOP("Merge"), "M", "merge"},
               {Tool::Insert, QT_TR_NOOP("Insert"), "I", "draw-freehand"},
               {Tool::Extend, QT_TR_NOOP("Extend"), "E", "draw-path"}};
  QMenu* tool_menu = menuBar()->addMenu(tr("&Tools"));
  for (const auto& t : tools) {
    QAction* a = tools_->addAction(tr(t.name));
    a->setCheckable(true);
    a->setShortcut(QKeySequence(t.key));
    a->setData(static_cast<int>(t.tool));
    a->setIcon(themed_icon(t.theme, QString::fromLatin1(t.name).toLower()));
    a->setObjectName(QString("tool_") + t.name);
    connect(a, &QAction::triggered, this, [this, tool = t.tool] { canvas_->set_tool(tool); });
    bar->addAction(a);
    tool_menu->addAction(a);
  }
  tool_action(Tool::Pick)->setChecked(true);
  canvas_->set_tool(Tool::Pick);
  bar->addSeparator();
  bar->addActions(edit_actions);
  layer_ = new QComboBox;
  layer_->setObjectName("layer");
  layer_->addItems(
      {tr("No layer"), tr("Shaded model"), tr("Rough contours"), tr("Simplified contours")});
  layer_->setCurrentIndex(1);
  layer_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  layer_->setToolTip(tr("The layer under the strokes"));
  connect(layer_, &QComboBox::currentIndexChanged, this,
          [this](int i) { canvas_->set_layer(static_cast<Layer>(i)); });
  bar->addWidget(layer_);
}

// Zoom, Fit, one toggle per dock and the tool bar, and the layout reset.
void MainWindow::build_view_menu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* in = view->addAction(tr("Zoom &in"), this, [this] { canvas_->zoom_by(1.25); });
  in->setObjectName("zoom_in");
  in->setShortcuts(keys(QKeySequence::ZoomIn, {QKeySequence("Ctrl+=")}));
  QAction* out = view->addAction(tr("Zoom &out"), this, [this] { canvas_->zoom_by(0.8); });
  out->setObjectName("zoom_out");
  out->setShortcuts(keys(QKeySequence::ZoomOut));
  QAction* fit = view->addAction(tr("&Fit"), canvas_, &StrokeCanvas::fit);
  fit->setObjectName("fit");
  fit->setShortcut(QKeySequence("Ctrl+0"));
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) {
    QAction* toggle = d->toggleViewAction();
    toggle->setObjectName("show_" + d->objectName());
    view->addAction(toggle);
  }
  for (QToolBar* b : findChildren<QToolBar*>(Qt::FindDirectChildrenOnly)) {
    QAction* toggle = b->toggleViewAction();
    toggle->setObjectName("show_" + b->objectName());
    view->addAction(toggle);
  }
  view->addSeparator();
  QAction* reset = view->addAction(tr("&Reset layout"), this, &MainWindow::reset_layout);
  reset->setObjectName("reset_layout");
}

void MainWindow::build_help_menu() {
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* guide = help->addAction(tr("&User guide"), this, [this] {
    const auto path = doc_file("docs/user-guide.md");
    if (!QDesktopServices::openUrl(QUrl::fromLocalFile(QString::fromStdString(path.string()))))
      report_note(this, tr("Could not open the user guide %1").arg(path.c_str()));
  });
  guide->setObjectName("user_guide");
  guide->setShortcuts(keys(QKeySequence::HelpContents, {QKeySequence("F1")}));
  QAction* shortcuts = help->addAction(tr("&Keyboard shortcuts"), this, [this] {
    QDialog* d = shortcuts_dialog();
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->open();
  });
  shortcuts->setObjectName("keyboard_shortcuts");
  help->addSeparator();
  help->addAction(tr("&About Suiboku"), this, [this] {
    QMessageBox::about(this, tr("About Suiboku"),
                       tr("<b>Suiboku %1</b><p>Turns a 3D model into an oriental ink painting "
                          "drawn by a Dobot Magician.</p>")
                           .arg(QCoreApplication::applicationVersion()));
  });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

// Every action with a shortcut, menu by menu: what Help → Keyboard shortcuts shows.
QDialog* MainWindow::shortcuts_dialog() {
  auto* d = new QDialog(this);
  d->setObjectName("shortcuts_dialog");
  d->setWindowTitle(tr("Keyboard shortcuts"));
  auto* table = new QTableWidget(0, 2, d);
  table->setObjectName("shortcuts_table");
  table->setHorizontalHeaderLabels({tr("Action"), tr("Keys")});
  table->horizontalHeader()->setStretchLastSection(true);
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (const QAction* menu : menuBar()->actions())
    for (const QAction* a : menu->menu()->actions()) {
      if (a->shortcuts().isEmpty()) continue;
      QStringList ks;
      for (const QKeySequence& k : a->shortcuts()) ks << k.toString(QKeySequence::NativeText);
      const int row = table->rowCount();
      table->insertRow(row);
      table->setItem(row, 0, new QTableWidgetItem(plain_text(menu) + " → " + plain_text(a)));
      table->setItem(row, 1, new QTableWidgetItem(ks.join(", ")));
    }
  table->resizeColumnsToContents();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, d);
  connect(buttons, &QDialogButtonBox::rejected, d, &QDialog::reject);
  auto* layout = new QVBoxLayout(d);
  layout->addWidget(table);
  layout->addWidget(buttons);
  d->resize(460, 520);
  return d;
}

void MainWindow::reset_layout() {
  restoreState(default_state_);
  for (QDockWidget* d : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) d->show();
  canvas_->fit();
}

}  // namespace suiboku::ui
