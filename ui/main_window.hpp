// The main window (paper Fig. 8): the stroke editor (ui/stroke_canvas.hpp) beside the live ink
// preview (ui/ink_preview.hpp); tools as checkable actions with shortcuts; the stroke panel
// (ui/style_panel.hpp); the undo history; Extract in the background (ui/extract_job.hpp) with
// progress and cancel; files — open a mesh or a project (dialog, command line, drag and drop),
// save / save as (atomic), recent files, export PNG / SVG — and autosave every 30 s with recovery
// after a crash. Settings (recent files, geometry) are kept with QSettings.
#pragma once

#include <QActionGroup>
#include <QComboBox>
#include <QMainWindow>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QUndoView>

#include "ui/document.hpp"
#include "ui/extract_job.hpp"
#include "ui/ink_preview.hpp"
#include "ui/model_view.hpp"
#include "ui/robot_panel.hpp"
#include "ui/stroke_canvas.hpp"
#include "ui/style_panel.hpp"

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
  ExtractJob* extract_job() { return &job_; }
  QAction* tool_action(Tool t);

 protected:
  void closeEvent(QCloseEvent*) override;
  void dragEnterEvent(QDragEnterEvent*) override;
  void dropEvent(QDropEvent*) override;

 private:
  void build_actions();
  void build_tool_bar(const QList<QAction*>& edit_actions);
  void connect_extract_job();
  void update_title();
  void add_recent(const QString& path);
  void rebuild_recent_menu();
  bool confirm_discard();
  Document doc_;
  StrokeCanvas* canvas_;
  InkPreview* preview_;
  StylePanel* panel_;
  RobotPanel* robot_;
  ModelView* model_;
  QUndoView* history_;
  ExtractJob job_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QComboBox* layer_;
  QActionGroup* tools_;
  QMenu* recent_menu_;
  QTimer autosave_timer_;
  QString mesh_path_;
};

}  // namespace suiboku::ui
