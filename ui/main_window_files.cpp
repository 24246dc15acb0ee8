// The main window's files: open (a mesh, a project, a drop, a recent file), save, save as, export,
// recover, close; each asks about unsaved edits first where it would lose them.
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QStatusBar>

#include "core/ink/ink_painting.hpp"
#include "core/ink/painting_svg.hpp"
#include "core/io/image_io.hpp"
#include "core/pipeline/project_painting.hpp"
#include "ui/failure_report.hpp"
#include "ui/main_window.hpp"

namespace suiboku::ui {
namespace {

bool is_project(const QString& path) {
  return path.endsWith(".suiboku", Qt::CaseInsensitive) ||
         path.endsWith(".suiboku.autosave", Qt::CaseInsensitive);
}

}  // namespace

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
        recent_->add(path);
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

bool MainWindow::save_to(const QString& path) {
  return guarded(this, tr("Save"), [&] {
    doc_.save(path.toStdString());
    autosave_.discard();
    QFile::remove(Autosave::untitled_path());
    recent_->add(path);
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

bool MainWindow::recover(const QString& autosave) {
  if (!open_path(autosave, true)) return false;
  // The painting belongs to the file it was autosaved for (none for an untitled one), unsaved.
  QString original = autosave;
  original.chop(QString(".autosave").size());
  doc_.mark_recovered(autosave == Autosave::untitled_path()
                          ? std::filesystem::path()
                          : std::filesystem::path(original.toStdString()));
  Autosave::recovered();
  statusBar()->showMessage(tr("Recovered %1; save it under a name to keep it").arg(autosave));
  return true;
}

// File → New and Close: the painting, asked about first, gives way to an empty one.
void MainWindow::close_painting() {
  if (!confirm_discard()) return;
  job_.cancel();
  mesh_job_.cancel();
  autosave_.discard();
  doc_.close_painting();
  canvas_->clear_selection();
  canvas_->fit();
  mesh_path_.clear();
  opening_mesh_.clear();
  model_->set_view(default_painting_view());
  up_->setCurrentIndex(0);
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

QString MainWindow::autosave_path() const {
  return autosave_.path();
}

void MainWindow::autosave_now() {
  autosave_.write_now();
}

QString MainWindow::pending_recovery() {
  return Autosave::pending();
}

QStringList MainWindow::recent_files() const {
  return RecentFiles::list();
}

}  // namespace suiboku::ui
