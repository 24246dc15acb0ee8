// The robot panel: where the painting goes to the arm. The port (serial ports found by
// libserialport, likely Magicians flagged, and "Simulated Dobot", which starts dobot-sim on a
// pseudo-terminal and shows the paper it painted), the calibration file, the stroke order, whether
// the handle is led for the calibrated brush's lag, the ink preview as the arm paints it, the
// plan's summary (strokes, dips, travel, estimated time); Draw / Pause / Resume / Stop with a
// progress bar and ETA; the arm's position drawn over the ink preview while it paints; alarms by
// name; and, when the painting's journal holds an unfinished drawing, Resume offered. The drawing
// runs on a worker thread (dobot/draw_session.hpp); the UI thread only shows its progress.
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QWidget>
#include <atomic>
#include <memory>

#include "core/planning/robot_program.hpp"
#include "dobot/draw_session.hpp"
#include "ui/document.hpp"
#include "ui/ink_preview.hpp"

namespace suiboku::ui {

class RobotPanel : public QWidget {
  Q_OBJECT

 public:
  RobotPanel(Document& doc, InkPreview& preview, QWidget* parent = nullptr);
  ~RobotPanel() override;  // stops a drawing (an emergency stop) and joins it within a second
  // Plans with the chosen calibration and order; false (with the reason shown) when refused.
  bool plan();
  void draw(bool resume = false);
  void pause();
  void stop();
  void set_sim_time_scale(double x) { sim_time_scale_ = x; }
  void refresh_ports();
  QComboBox* ports() { return ports_; }
  // Plans and the physical preview use this calibration file from now on.
  void use_calibration(const QString& path);
  QCheckBox* physical_preview() { return physical_; }
  QCheckBox* lead() { return lead_; }
  QPushButton* resume_button() { return resume_; }
  QLabel* status() { return status_; }
  QLabel* summary() { return summary_; }
  const QImage& sim_paper() const { return sim_paper_; }
  bool drawing() const { return watcher_.isRunning(); }
  std::filesystem::path journal_path() const;

 signals:
  // The drawing ended: finished, paused, stopped, or failed (with the message).
  void drawing_ended(const QString& how);

 private:
  bool start_sim(QString& port);
  void stop_sim();
  void show_progress(const dobot::DrawProgress& p, int done, int strokes,
                     const Eigen::Vector3d& arm);
  void update_buttons();
  // The listed port whose text is shown, else the text as typed (a path).
  QString chosen_port() const;
  void show_width_warnings();
  void apply_physical_preview();
  void add_link_rows(QFormLayout* form);
  void add_plan_choices(QFormLayout* form);
  void add_drawing_rows(QFormLayout* form);
  Document& doc_;
  InkPreview& preview_;
  QComboBox *ports_, *order_;
  QCheckBox *lead_, *physical_;
  QLineEdit* calibration_;
  QPushButton *plan_, *draw_, *pause_, *resume_, *stop_;
  QLabel *summary_, *status_, *paper_view_;
  QProgressBar* progress_;
  std::optional<RobotProgram> program_;
  Calibration calibration_data_;
  // How a drawing ended, as the worker tells it; told to the user (translated) on the UI thread.
  struct DrawEnd {
    enum class Kind { AlreadyComplete, Finished, Paused, Stopped, Failed } kind = Kind::Failed;
    int done = 0, strokes = 0;
    QString error;  // Failed: why
  };
  static QString describe(const DrawEnd& end);
  QFutureWatcher<DrawEnd> watcher_;
  std::atomic<dobot::DobotClient*> client_{nullptr};
  // Stop (or the window closing) asked before the worker's client was ready: it stops at once.
  std::atomic<bool> stop_asked_{false};
  std::unique_ptr<QProcess> sim_;
  std::unique_ptr<QTemporaryDir> sim_dir_;
  double sim_time_scale_ = 10.0;
  QImage sim_paper_;
};

}  // namespace suiboku::ui
