#include "ui/main_window.hpp"

#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QResizeEvent>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>

#include "core/base/error.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/ink/painting_svg.hpp"
#include "core/io/data_files.hpp"
#include "core/io/image_io.hpp"
#include "core/pipeline/project_painting.hpp"
#include "ui/failure_report.hpp"
#include "ui/painting_summary.hpp"
#include "ui/up_axis_box.hpp"

namespace suiboku::ui {
namespace {

bool is_project(const QString& path) {
  return path.endsWith(".suiboku", Qt::CaseInsensitive) ||
         path.endsWith(".suiboku.autosave", Qt::CaseInsensitive);
}

QString untitled_autosave() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return dir + "/untitled.suiboku.autosave";
}

// A dock's panel in a scroll area: on a small screen the docks shrink (and scroll) instead of
// making the window taller than the screen; as wide as the panel needs, never scrolled sideways.
QWidget* scrolled(QWidget* panel) {
  auto* area = new QScrollArea;
  area->setObjectName(panel->objectName() + "_scroll");
  area->setWidget(panel);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  area->setMinimumWidth(panel->minimumSizeHint().width() +
                        area->style()->pixelMetric(QStyle::PM_ScrollBarExtent));
  return area;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("main_window");
  setAcceptDrops(true);
  canvas_ = new StrokeCanvas(doc_);
  canvas_->setObjectName("canvas");
  preview_ = new InkPreview(doc_);
  preview_->setObjectName("preview");
  auto* split = new QSplitter;
  split->addWidget(canvas_);
  auto* preview_pane = new QWidget;  // the painting and its statistics under it
  auto* pane = new QVBoxLayout(preview_pane);
  pane->setContentsMargins(0, 0, 0, 0);
  pane->addWidget(preview_, 1);
  pane->addWidget(new PaintingSummary(doc_));
  split->addWidget(preview_pane);
  setCentralWidget(split);

  panel_ = new StylePanel(doc_, [this] { return canvas_->selection(); });
  auto* dock = new QDockWidget(tr("Strokes"), this);
  dock->setObjectName("strokes_dock");
  dock->setWidget(scrolled(panel_));
  addDockWidget(Qt::RightDockWidgetArea, dock);
  connect(canvas_, &StrokeCanvas::selection_changed, panel_, &StylePanel::refresh);

  model_ = new ModelView;
  model_->setObjectName("model_view");
  auto* mdock = new QDockWidget(tr("Model"), this);
  mdock->setObjectName("model_dock");
  mdock->setWidget(model_pane());
  addDockWidget(Qt::LeftDockWidgetArea, mdock);
  connect(&doc_, &Document::layers_changed, this, &MainWindow::show_document_view);
  connect(model_, &ModelView::view_changed, this, [this] {
    use_model_view_ = true;
    statusBar()->showMessage(tr("New viewpoint: Extract (Ctrl+E) draws it"), 3000);
  });
  connect_live_view();

  robot_ = new RobotPanel(doc_, *preview_);
  robot_->setObjectName("robot_panel");
  auto* rdock = new QDockWidget(tr("Robot"), this);
  rdock->setObjectName("robot_dock");
  rdock->setWidget(scrolled(robot_));
  addDockWidget(Qt::RightDockWidgetArea, rdock);

  history_ = new QUndoView(doc_.undo_stack());
  history_->setObjectName("history");
  auto* hdock = new QDockWidget(tr("History"), this);
  hdock->setObjectName("history_dock");
  hdock->setWidget(history_);
  addDockWidget(Qt::LeftDockWidgetArea, hdock);  // under the model: the right side keeps its height

  connect_extract_job();
  connect_mesh_job();
  locate_mesh_ = [this](const QString& missing) {
    return QFileDialog::getOpenFileName(this,
                                        tr("Locate the mesh %1").arg(QFileInfo(missing).fileName()),
                                        {}, tr("Meshes (*.ply *.obj *.off *.stl *.gltf *.glb)"));
  };
  connect(canvas_, &StrokeCanvas::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 5000); });
  connect(&doc_, &Document::file_changed, this, &MainWindow::update_title);

  build_actions();
  autosave_timer_.setInterval(30000);
  connect(&autosave_timer_, &QTimer::timeout, this, &MainWindow::autosave_now);
  autosave_timer_.start();
  default_state_ = saveState();
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  update_title();
}

void MainWindow::resizeEvent(QResizeEvent* e) {
  QMainWindow::resizeEvent(e);
  const QSize before = e->oldSize(), after = e->size();
  if (!isVisible() || before.width() <= 0 || before.height() <= 0 || before == after) return;
  // The layout has already given the window's new room to the centre: scale each dock back to
  // its share (its width across the window, its height down it).
  QList<QDockWidget*> docks;
  QList<int> widths, heights;
  for (QDockWidget* d : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) {
    if (!d->isVisible() || d->isFloating()) continue;
    docks.append(d);
    widths.append(d->width() * after.width() / before.width());
    heights.append(d->height() * after.height() / before.height());
  }
  if (docks.isEmpty()) return;
  resizeDocks(docks, widths, Qt::Horizontal);
  resizeDocks(docks, heights, Qt::Vertical);
}

// The progress bar, its Cancel button and what the window does when Extract ends.
void MainWindow::connect_extract_job() {
  progress_ = new QProgressBar;
  progress_->setObjectName("extract_progress");
  progress_->setRange(0, 100);
  progress_->setVisible(false);
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setVisible(false);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(cancel_, &QPushButton::clicked, &job_, &ExtractJob::cancel);
  connect(&job_, &ExtractJob::progress, this, [this](int v, const QString& stage) {
    progress_->setValue(v);
    statusBar()->showMessage(tr("Extracting: %1").arg(stage));
  });
  const auto job_over = [this] { busy(false, 100); };
  connect(&job_, &ExtractJob::done, this, [this, job_over](const std::shared_ptr<Extraction>& e) {
    job_over();
    if (!opening_mesh_.isEmpty()) {
      // Another mesh is another painting: untitled, so Save never writes it over the project
      // that was open (its edits were asked about in open_path).
      QFile::remove(autosave_path());
      doc_.close_painting();
      add_recent(std::exchange(opening_mesh_, QString()));
    }
    doc_.set_extraction(std::move(*e));
    if (!up_->choice() && doc_.project().orbit) up_->show_guess(doc_.project().orbit->up);
    statusBar()->showMessage(tr("Extracted %1 polylines, %2 strokes picked")
                                 .arg(doc_.project().polylines.size())
                                 .arg(doc_.strokes().num_picked()),
                             5000);
  });
  connect(&job_, &ExtractJob::failed, this, [this, job_over](const QString& m) {
    job_over();
    remove_recent(std::exchange(opening_mesh_, QString()));
    report_failure(this, tr("Extract"), m);
  });
  connect(&job_, &ExtractJob::cancelled, this, [this, job_over] {
    job_over();
    opening_mesh_.clear();
    report_note(this, tr("Extract cancelled"));
  });
}

// The reopened project's mesh, loaded: shown in the model view and as the shaded layer.
void MainWindow::connect_mesh_job() {
  connect(cancel_, &QPushButton::clicked, &mesh_job_, &MeshJob::cancel);
  connect(&mesh_job_, &MeshJob::loaded, this, [this](const std::shared_ptr<LoadedMesh>& m) {
    busy(false, 100);
    doc_.set_mesh_layers(m->mesh, m->shaded);
    report_note(this, tr("Loaded the mesh %1").arg(mesh_path_), 3000);
  });
  connect(&mesh_job_, &MeshJob::failed, this, [this](const QString& m) {
    busy(false, 100);
    report_failure(this, tr("Loading the mesh"), m);
  });
  connect(&mesh_job_, &MeshJob::cancelled, this, [this] {
    busy(false, 100);
    report_note(this, tr("Loading the mesh cancelled"));
  });
}

// The live view: the overlay follows every rendering of the model view, the painting the pause.
void MainWindow::connect_live_view() {
  pause_timer_.setSingleShot(true);
  pause_timer_.setInterval(100);  // the mouse at rest: 100 ms of no view change
  const auto overlay = [this] {
    if (model_->has_mesh()) live_.request_overlay(model_->camera(), doc_.project().options.lines);
  };
  connect(model_, &ModelView::rendered, this, overlay);
  connect(model_, &ModelView::view_changed, &pause_timer_, qOverload<>(&QTimer::start));
  connect(&pause_timer_, &QTimer::timeout, this, [this] {
    const auto session = live_.session();
    if (session && !job_.running() && session->mesh_path() == mesh_path_.toStdString())
      live_.request_painting(current_request());
  });
  connect(&live_, &LiveView::session_ready, this, overlay);
  connect(&live_, &LiveView::overlay_ready, model_, &ModelView::set_overlay);
  connect(&live_, &LiveView::painting_ready, this, [this](const std::shared_ptr<const Project>& p) {
    preview_->show_view(p);
    statusBar()->showMessage(tr("Preview of this view: Extract (Ctrl+E) keeps it"), 3000);
  });
  connect(&live_, &LiveView::painting_failed, this,
          [this](const QString& m) { report_note(this, tr("No preview: %1").arg(m)); });
}

// The progress bar and its Cancel button; range 0: a job without steps (busy).
void MainWindow::busy(bool on, int range) {
  progress_->setRange(0, range);
  progress_->setValue(0);
  progress_->setVisible(on);
  cancel_->setVisible(on);
}

// What the document shows changed (an extraction, its undo, a project opened, its mesh loaded):
// the model view follows — its mesh, the painting's orbit, pan and zoom — and so does Extract.
void MainWindow::show_document_view() {
  const Layers& l = doc_.layers();
  if (l.mesh.get() != model_->mesh_ptr()) model_->set_mesh(l.mesh);
  const Project& p = doc_.project();
  if (!p.mesh_path.empty()) mesh_path_ = QString::fromStdString(p.mesh_path.string());
  if (!l.mesh)
    live_.clear();
  else if (l.mesh.get() != live_.mesh())  // a mesh of its own: its warm session, built aside
    live_.set_mesh(mesh_path_.toStdString(), l.mesh, default_model_path());
  if (p.orbit)
    model_->set_view(*p.orbit, p.pan, p.zoom);
  else if (!p.strokes.strokes.empty())
    model_->set_camera(p.camera);  // a fixed camera, e.g. from `suiboku-cli paint --camera`
  use_model_view_ = p.orbit.has_value() || p.strokes.strokes.empty();
}

MainWindow::~MainWindow() {
  job_.cancel();
  mesh_job_.cancel();
  live_.cancel_painting();
  qDeleteAll(findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly));
  delete takeCentralWidget();
}

QAction* MainWindow::tool_action(Tool t) {
  for (QAction* a : tools_->actions())
    if (a->data().toInt() == static_cast<int>(t)) return a;
  return nullptr;
}

void MainWindow::update_title() {
  const QString name = doc_.file().empty()
                           ? QString("untitled")
                           : QFileInfo(QString::fromStdString(doc_.file().string())).fileName();
  setWindowTitle(name + (doc_.modified() ? " *" : "") + " — Suiboku");
}

bool MainWindow::open_path(const QString& path, bool quiet) {
  // A project or a mesh starts another painting: unsaved edits are asked about first.
  if (!confirm_discard()) return false;
  return guarded(
      this, tr("Open"),
      [&] {
        if (is_project(path)) {
          open_project_file(path);
        } else {
          mesh_path_ = path;
          use_model_view_ = true;
          model_->set_view(default_painting_view());
          canvas_->fit();
          const bool was_running = job_.running();
          opening_mesh_ = path;  // a recent file once it extracted
          extract();             // the painting before gives way once it succeeded
          if (was_running) opening_mesh_.clear();  // refused: Extract was already running
          return;
        }
        add_recent(path);
      },
      quiet ? Report::StatusBar : Report::Dialog);
}

// Throws Error. The mesh is looked for, then loaded in the background.
void MainWindow::open_project_file(const QString& path) {
  mesh_job_.cancel();
  const MeshCheck check = doc_.open_project(path.toStdString());  // throws before any change
  // Its axis, as chosen: Extract then re-extracts the saved view.
  if (doc_.project().orbit) up_->show_axis(doc_.project().orbit->up);
  canvas_->fit();
  find_project_mesh(check);
}

void MainWindow::find_project_mesh(MeshCheck check) {
  if (check.status == MeshStatus::Missing) {
    const QString located = locate_mesh_(QString::fromStdString(doc_.project().mesh_path.string()));
    if (located.isEmpty()) {
      report_note(this, QString::fromStdString(check.warning) + " — Extract needs it", 0);
      return;
    }
    check = doc_.relocate_mesh(located.toStdString());
    mesh_path_ = located;
  }
  const QString warning = QString::fromStdString(check.warning);
  if (check.status == MeshStatus::Missing) {
    report_failure(this, tr("Locating the mesh"), warning);
    return;
  }
  if (check.status == MeshStatus::Changed)
    report_warning(this, tr("The mesh has changed"),
                   warning + "\n\nThe strokes are kept; Extract draws the mesh as it is now.");
  busy(true, 0);
  mesh_job_.start(mesh_path_.toStdString(), doc_.project().camera);
}

void MainWindow::extract() {
  if (mesh_path_.isEmpty()) {
    report_note(this, tr("Nothing to extract: open a mesh first (File → Open mesh, Ctrl+Shift+O)"));
    return;
  }
  if (job_.running()) {
    report_note(this, tr("Extract is already running"));
    return;
  }
  const ExtractRequest r = current_request();
  mesh_job_.cancel();  // the extraction brings its own mesh
  live_.cancel_painting();
  pause_timer_.stop();
  busy(true, 100);
  std::shared_ptr<const ViewSession> session = live_.session();
  if (session && session->mesh_path() != r.mesh_path) session.reset();  // another mesh: read it
  job_.start(r, std::move(session));
}

ExtractRequest MainWindow::current_request() const {
  ExtractRequest r;
  r.mesh_path = mesh_path_.toStdString();
  r.view.orbit = model_->view();
  r.view.pan = model_->pan();
  r.view.zoom = model_->zoom();
  r.model_path = default_model_path();
  r.view.guess_up = !up_->choice().has_value();  // Auto: core's guess, as `paint` makes it
  if (!doc_.file().empty() || !doc_.strokes().strokes.empty()) {
    r.options = doc_.project().options;
    r.painting = doc_.project().painting;
    r.view.width = doc_.project().camera.width;
    r.view.height = doc_.project().camera.height;
  }
  if (!use_model_view_) {  // the project's fixed camera, until the view is moved
    r.view.orbit.reset();
    r.view.camera = doc_.project().camera;
  }
  return r;
}

bool MainWindow::save_to(const QString& path) {
  return guarded(this, tr("Save"), [&] {
    doc_.save(path.toStdString());
    QFile::remove(autosave_path());
    QFile::remove(untitled_autosave());
    add_recent(path);
    report_note(this, tr("Saved %1").arg(path), 3000);
  });
}

bool MainWindow::export_png(const QString& path) {
  return guarded(this, tr("Export PNG"), [&] {
    const Project& p = doc_.project();
    write_png(path.toStdString(), render_painting(painting_strokes(p), painting_options(p)));
  });
}

bool MainWindow::export_svg(const QString& path) {
  return guarded(this, tr("Export SVG"), [&] {
    const Project& p = doc_.project();
    save_painting_svg(path.toStdString(), painting_strokes(p), painting_options(p));
  });
}

QString MainWindow::autosave_path() const {
  return doc_.file().empty() ? untitled_autosave()
                             : QString::fromStdString(doc_.file().string()) + ".autosave";
}

void MainWindow::autosave_now() {
  if (!doc_.modified() || doc_.strokes().strokes.empty()) return;
  const QString path = autosave_path();
  QDir().mkpath(QFileInfo(path).absolutePath());
  guarded(
      this, tr("Autosave"),
      [&] {
        doc_.save(path.toStdString(), true);
        QSettings().setValue("autosave/pending", path);
      },
      Report::StatusBar);
}

QString MainWindow::pending_recovery() {
  const QString p = QSettings().value("autosave/pending").toString();
  return !p.isEmpty() && QFileInfo::exists(p) ? p : QString();
}

bool MainWindow::recover(const QString& autosave) {
  if (!open_path(autosave, true)) return false;
  // The painting belongs to the file it was autosaved for (none for an untitled one), unsaved.
  QString original = autosave;
  original.chop(QString(".autosave").size());
  doc_.mark_recovered(autosave == untitled_autosave()
                          ? std::filesystem::path()
                          : std::filesystem::path(original.toStdString()));
  QSettings().remove("autosave/pending");
  statusBar()->showMessage(tr("Recovered %1; save it under a name to keep it").arg(autosave));
  return true;
}

// Only files that opened, never an autosave (recover() opens those); stored absolute, so an
// entry opens whatever folder the next session starts in.
void MainWindow::add_recent(const QString& typed) {
  if (typed.endsWith(".autosave", Qt::CaseInsensitive)) return;
  const QString path = QFileInfo(typed).absoluteFilePath();
  QSettings s;
  QStringList recent = s.value("files/recent").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > 8) recent.removeLast();
  s.setValue("files/recent", recent);
  rebuild_recent_menu();
}

void MainWindow::remove_recent(const QString& typed) {
  if (typed.isEmpty()) return;
  QSettings s;
  QStringList recent = s.value("files/recent").toStringList();
  if (recent.removeAll(typed) + recent.removeAll(QFileInfo(typed).absoluteFilePath()) == 0) return;
  s.setValue("files/recent", recent);
  rebuild_recent_menu();
}

QStringList MainWindow::recent_files() const {
  return QSettings().value("files/recent").toStringList();
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList recent = recent_files();
  for (const QString& p : recent) {
    QAction* a = recent_menu_->addAction(QFileInfo(p).fileName(), this, [this, p] {
      if (!open_path(p)) remove_recent(p);  // a file that no longer opens leaves the list
    });
    a->setToolTip(p);
    a->setStatusTip(p);
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

// File → New and Close: the painting, asked about first, gives way to an empty one.
void MainWindow::close_painting() {
  if (!confirm_discard()) return;
  job_.cancel();
  mesh_job_.cancel();
  QFile::remove(autosave_path());
  doc_.close_painting();
  canvas_->clear_selection();
  canvas_->fit();
  mesh_path_.clear();
  opening_mesh_.clear();
  model_->set_view(default_painting_view());
  up_->setCurrentIndex(0);
}

// The model view with the up-axis choice under it.
QWidget* MainWindow::model_pane() {
  up_ = new UpAxisBox;
  connect(up_, &UpAxisBox::chosen, this, [this](std::optional<UpAxis> up) {
    if (up) {
      OrbitView v = model_->view();
      v.up = *up;
      model_->set_view(v, model_->pan(), model_->zoom());
    }
    use_model_view_ = true;
    pause_timer_.start();
    statusBar()->showMessage(tr("New up axis: Extract (Ctrl+E) draws it"), 3000);
  });
  auto* pane = new QWidget;
  auto* layout = new QVBoxLayout(pane);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(model_, 1);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Up")));
  row->addWidget(up_, 1);
  layout->addLayout(row);
  return pane;
}

// The project's name (or "untitled") with the given suffix, beside the project.
QString MainWindow::suggested_name(const QString& suffix) const {
  if (doc_.file().empty()) {
    const QString base = mesh_path_.isEmpty() ? tr("untitled") : QFileInfo(mesh_path_).baseName();
    return QDir::home().filePath(base + "." + suffix);
  }
  const QFileInfo f(QString::fromStdString(doc_.file().string()));
  return f.dir().filePath(f.completeBaseName() + "." + suffix);
}

bool MainWindow::save_as() {
  const QString p = QFileDialog::getSaveFileName(
      this, tr("Save project as"), suggested_name("suiboku"), tr("Suiboku (*.suiboku)"));
  return !p.isEmpty() && save_to(p);
}

void MainWindow::export_asked(const QString& format) {
  if (doc_.strokes().strokes.empty()) {
    report_note(this, tr("Nothing to export: open a mesh or a project first"));
    return;
  }
  const QString p = QFileDialog::getSaveFileName(this, tr("Export %1").arg(format.toUpper()),
                                                 suggested_name(format),
                                                 tr("%1 (*.%2)").arg(format.toUpper(), format));
  if (p.isEmpty()) return;
  if (format == "png" ? export_png(p) : export_svg(p)) report_note(this, tr("Exported %1").arg(p));
}

// Edit → Delete: the selected strokes, as one undo step.
void MainWindow::delete_selection() {
  const std::set<std::uint64_t>& sel = canvas_->selection();
  if (sel.empty()) {
    report_note(this, tr("Nothing selected: select strokes with the Select tool (S) first"));
    return;
  }
  const std::vector<std::uint64_t> ids(sel.begin(), sel.end());
  guarded(this, tr("Delete"), [&] { doc_.push_edit(edit_delete(doc_.strokes(), ids)); });
}

bool MainWindow::confirm_discard() {
  if (!doc_.modified()) return true;
  // Cancel is the default: Enter (or Escape) after Ctrl+Q keeps the window and the work.
  QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                  tr("The painting has unsaved changes. Save them first?"),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName("unsaved_changes");
  box.setDefaultButton(QMessageBox::Cancel);
  box.setEscapeButton(QMessageBox::Cancel);
  const int answer = box.exec();
  if (answer == QMessageBox::Discard) return true;
  if (answer != QMessageBox::Save) return false;
  const QString path =
      doc_.file().empty()
          ? QFileDialog::getSaveFileName(this, tr("Save project"), {}, tr("Suiboku (*.suiboku)"))
          : QString::fromStdString(doc_.file().string());
  return !path.isEmpty() && save_to(path);
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!confirm_discard()) {
    e->ignore();
    return;
  }
  // Whatever runs winds down now; the destructor joins it (within a second: each job's reader
  // runs in a child process that a cancel kills, the drawing stops at once).
  job_.cancel();
  mesh_job_.cancel();
  robot_->stop();
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  s.remove("autosave/pending");  // a clean exit leaves nothing to recover
  QFile::remove(autosave_path());
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  if (open_dropped(*e->mimeData())) e->acceptProposedAction();
}

bool MainWindow::open_dropped(const QMimeData& data) {
  for (const QUrl& u : data.urls())
    if (u.isLocalFile()) return open_path(u.toLocalFile());
  return false;
}

}  // namespace suiboku::ui
