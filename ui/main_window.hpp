// The main window (paper Fig. 8): the stroke editor (ui/stroke_canvas.hpp) beside the live ink
// preview (ui/ink_preview.hpp); tools as checkable actions with shortcuts; the stroke panel
// (ui/style_panel.hpp); the undo history; Extract in the background (ui/extract_job.hpp) with
// progress and cancel; files — open a mesh or a project (dialog, command line, drag and drop),
// save / save as (atomic), recent files (ui/recent_files.hpp), export PNG / SVG — and autosave
// every 30 s with recovery after a crash (ui/autosave.hpp). Geometry and dock state are kept with
// QSettings. The window is built here (ui/main_window.cpp: the centre, the docks, the jobs and
// the live view), its menus and tool bar in ui/main_window_actions.cpp, its file operations in
// ui/main_window_files.cpp.
//
// The data-loss paths: Extract and Open mesh are one undo step each (ui/extract_command);
// opening a project over unsaved edits, and closing, ask Save / Discard / Cancel (Cancel the
// default); a reopened project shows its mesh (found relative to the project first and checked
// by SHA-256, the user asked to locate it when missing — locate_mesh(), replaceable for tests —
// and warned, naming the file, when it changed) in the model view at its saved orbit, pan and
// zoom, loaded in the background (ui/mesh_job.hpp), so Extract re-extracts the saved view; a
// project with a fixed camera (no orbit) re-extracts that camera until the view is moved.
// Closing cancels whatever runs (Extract, the mesh load, a drawing) and returns within 2 s.
//
// Choosing the viewpoint live (ui/live_view.hpp): the mesh the document shows gets a
// warm view session, built in the background; while the user orbits, the model view shows the
// view's visible lines, and 100 ms after the view last changed the preview shows the
// automatically selected painting of that view at 512² — neither touches the document or the
// undo history. Extract then runs from the session (no re-read, the net warm) as one undo step.
#pragma once

#include <QActionGroup>
#include <QComboBox>
#include <QDialog>
#include <QMainWindow>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QUndoView>
#include <functional>
#include <memory>

#include "ui/autosave.hpp"
#include "ui/document.hpp"
#include "ui/extract_job.hpp"
#include "ui/ink_preview.hpp"
#include "ui/live_view.hpp"
#include "ui/mesh_job.hpp"
#include "ui/model_view.hpp"
#include "ui/recent_files.hpp"
#include "ui/robot_panel.hpp"
#include "ui/stroke_canvas.hpp"
#include "ui/style_panel.hpp"
#include "ui/up_axis_box.hpp"

namespace suiboku::ui {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  // The widgets go first: they refer to the document, a member that outlives them otherwise not.
  ~MainWindow() override;
  // A mesh (.ply, .obj, … — extracted at once) or a project (.suiboku). False, with a message
  // box unless `quiet`, when it cannot be opened.
  bool open_path(const QString& path, bool quiet = false);
  void extract();
  bool save_to(const QString& path);
  bool export_png(const QString& path);
  bool export_svg(const QString& path);
  // Where the current document autosaves; writes it now when modified.
  QString autosave_path() const;
  void autosave_now();
  // A leftover autosave from a session that did not end cleanly, if any.
  static QString pending_recovery();
  bool recover(const QString& autosave);
  // What a drop on the window opens: the first local file among the dropped URLs.
  bool open_dropped(const QMimeData& data);

  Document& document() { return doc_; }
  StrokeCanvas* canvas() { return canvas_; }
  InkPreview* preview() { return preview_; }
  StylePanel* style_panel() { return panel_; }
  RobotPanel* robot_panel() { return robot_; }
  ModelView* model_view() { return model_; }
  UpAxisBox* up_axis_box() { return up_; }
  ExtractJob* extract_job() { return &job_; }
  MeshJob* mesh_job() { return &mesh_job_; }
  LiveView* live_view() { return &live_; }
  // What Extract would extract now: the model view's view (or the project's fixed camera), the
  // document's options and painting settings.
  ExtractRequest current_request() const;
  QAction* tool_action(Tool t);
  // File → New / Close (asks about unsaved edits first), Edit → Delete (the selection).
  void close_painting();
  void delete_selection();
  // Files that opened, newest first (QSettings "files/recent"); never an autosave.
  QStringList recent_files() const;
  // Help → Keyboard shortcuts: every menu action with its keys (not shown; the caller opens it).
  QDialog* shortcuts_dialog();
  // "TIP (Ctrl+Z)": a tooltip that gives the action's shortcut.
  static QString with_shortcut(const QString& tip, const QAction* a);
  // Asked for a reopened project's missing mesh (its recorded path): the file the user picks, or
  // "" to go on without it. A file dialog unless replaced (tests answer without a modal dialog).
  void set_locate_mesh(std::function<QString(const QString& missing)> locate) {
    locate_mesh_ = std::move(locate);
  }
  // The calibration wizard's Finish wrote `path`: asked whether the robot panel should use it
  // (a message box unless replaced: tests answer), it does when the answer is yes.
  void offer_calibration(const QString& path);
  void set_ask_use_calibration(std::function<bool(const QString& path)> ask) {
    ask_use_calibration_ = std::move(ask);
  }

 protected:
  void closeEvent(QCloseEvent*) override;
  // The docks keep their share of the window: each docked one scales with it (at
  // 2560 × 1440 the docks grow instead of the canvases taking all the new room).
  void resizeEvent(QResizeEvent*) override;
  void dragEnterEvent(QDragEnterEvent*) override;
  void dropEvent(QDropEvent*) override;

 private:
  void build_centre();
  void build_docks();
  void build_actions();
  void build_file_menu();
  void build_tool_bar(const QList<QAction*>& edit_actions);
  void build_view_menu();
  void build_help_menu();
  void reset_layout();
  bool save_as();
  void export_asked(const QString& format);
  QString suggested_name(const QString& suffix) const;
  void connect_extract_job();
  void connect_mesh_job();
  void connect_live_view();
  QWidget* model_pane();
  void open_project_file(const QString& path);
  void find_project_mesh(MeshCheck check);
  void show_document_view();
  void busy(bool on, int range);
  void update_title();
  bool confirm_discard();
  Document doc_;
  StrokeCanvas* canvas_;
  InkPreview* preview_;
  StylePanel* panel_;
  RobotPanel* robot_;
  ModelView* model_;
  UpAxisBox* up_;
  QUndoView* history_;
  ExtractJob job_;
  MeshJob mesh_job_;
  LiveView live_;
  QTimer pause_timer_;  // the view's painting once the mouse pauses
  std::function<QString(const QString&)> locate_mesh_;
  std::function<bool(const QString&)> ask_use_calibration_;
  bool use_model_view_ = true;  // false: Extract re-extracts the project's fixed camera
  QProgressBar* progress_;
  QPushButton* cancel_;
  QComboBox* layer_;
  QActionGroup* tools_;
  std::unique_ptr<RecentFiles> recent_;
  Autosave autosave_{doc_, this};
  QString mesh_path_;
  QString opening_mesh_;      // a mesh being opened: a recent file once extracted
  QByteArray default_state_;  // the docks as built: View → Reset layout
};

}  // namespace suiboku::ui
