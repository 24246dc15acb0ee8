#include "ui/main_window.hpp"

#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QResizeEvent>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>

#include "core/base/error.hpp"
#include "core/io/data_files.hpp"
#include "ui/failure_report.hpp"
#include "ui/painting_summary.hpp"
#include "ui/up_axis_box.hpp"

namespace suiboku::ui {
namespace {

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

// The docked panel `panel`, titled, named NAME_dock.
QDockWidget* dock(QMainWindow* w, const QString& title, const QString& name, QWidget* panel,
                  Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, w);
  d->setObjectName(name + "_dock");
  d->setWidget(panel);
  w->addDockWidget(area, d);
  return d;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("main_window");
  setAcceptDrops(true);
  build_centre();
  build_docks();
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
  ask_use_calibration_ = [this](const QString& path) {
    return QMessageBox::question(this, tr("Use the new calibration"),
                                 tr("Use %1 in the robot panel for plans and the preview?")
                                     .arg(QFileInfo(path).fileName()),
                                 QMessageBox::Yes | QMessageBox::No,
                                 QMessageBox::Yes) == QMessageBox::Yes;
  };

  build_actions();
  default_state_ = saveState();
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  update_title();
}

// The stroke editor beside the ink preview, with the painting's statistics under it.
void MainWindow::build_centre() {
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
}

// The model (and the history under it) on the left, the strokes and the robot on the right.
void MainWindow::build_docks() {
  panel_ = new StylePanel(doc_, [this] { return canvas_->selection(); });
  dock(this, tr("Strokes"), "strokes", scrolled(panel_), Qt::RightDockWidgetArea);
  connect(canvas_, &StrokeCanvas::selection_changed, panel_, &StylePanel::refresh);

  model_ = new ModelView;
  model_->setObjectName("model_view");
  dock(this, tr("Model"), "model", model_pane(), Qt::LeftDockWidgetArea);
  connect(&doc_, &Document::layers_changed, this, &MainWindow::show_document_view);
  connect(model_, &ModelView::view_changed, this, [this] {
    use_model_view_ = true;
    statusBar()->showMessage(tr("New viewpoint: Extract (Ctrl+E) draws it"), 3000);
  });
  connect_live_view();

  robot_ = new RobotPanel(doc_, *preview_);
  robot_->setObjectName("robot_panel");
  dock(this, tr("Robot"), "robot", scrolled(robot_), Qt::RightDockWidgetArea);

  history_ = new QUndoView(doc_.undo_stack());
  history_->setObjectName("history");
  // Under the model: the right side keeps its height.
  dock(this, tr("History"), "history", history_, Qt::LeftDockWidgetArea);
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
      autosave_.discard();
      doc_.close_painting();
      recent_->add(std::exchange(opening_mesh_, QString()));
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
    recent_->remove(std::exchange(opening_mesh_, QString()));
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

void MainWindow::offer_calibration(const QString& path) {
  if (ask_use_calibration_(path)) {
    robot_->use_calibration(path);
    report_note(this, tr("The robot panel uses %1").arg(path), 5000);
  }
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
  autosave_.end_session();
  e->accept();
}

}  // namespace suiboku::ui
