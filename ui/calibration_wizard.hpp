// Robot → Calibrate…: calibration of a real Magician as a QWizard, the same steps as
// `suiboku-cli calibrate probe | sheet | measure` (docs/calibration.md) through the same code
// (dobot/probe_session, core/robot/probe_fit, calibration_sheet, sheet_measure):
//   connect   the port (a serial port, or dobot-sim's pseudo-terminal), connect, home
//   corners   the jog pad (ui/calibration_jog_pad.hpp) onto ≥ 3 paper corners: the plane's largest
//             residual and tilt shown, implausible corners refused naming the probe
//   stones    the tip onto each ink stone's surface over its centre
//   tip       over the paper's centre, stepped down 0.5 mm until the user says it touches
//   sheet     the test sheet painted (on a worker thread: dobot/draw_session)
//   photo     the phone's photo opened and measured, the detected marks drawn over it
//   fit       the fit plot, w, b, R² and each stroke's residual
//   save      where the calibration goes: written (atomically) at Finish and only then
// Every page can go back and keeps what it held; Cancel writes nothing.
#pragma once

#include <QFutureWatcher>
#include <QLabel>
#include <QWizard>
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>

#include "core/calibration/calibration_sheet.hpp"
#include "core/calibration/sheet_measure.hpp"
#include "core/robot/calibration.hpp"
#include "dobot/client.hpp"
#include "dobot/probe_session.hpp"
#include "dobot/transport.hpp"

namespace suiboku::ui {

// What the pages share. The arm is used from the UI thread except while the sheet is painted.
struct CalibrationState {
  Calibration base;
  std::unique_ptr<dobot::Link> link;
  std::unique_ptr<dobot::DobotClient> client;
  std::unique_ptr<dobot::ProbeSession> probe;
  bool homed = false;
  std::optional<CalibrationSheet> sheet;  // once painted
  cv::Mat photo;
  std::optional<SheetMeasurement> measurement;
  std::optional<Calibration> result;  // what Finish writes
};

class CalibrationWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { Connect, Corners, Stones, Tip, Sheet, Photo, Fit, Save };
  // `base`: the calibration whose arm, speeds and margins the probes complete.
  explicit CalibrationWizard(const std::filesystem::path& base, QWidget* parent = nullptr);
  ~CalibrationWizard() override;  // stops a sheet being painted and waits for it
  CalibrationState& state() { return state_; }
  // Runs `what` on the arm; an Error (or the sheet being painted) is shown in `status`.
  bool with_arm(QLabel* status, const std::function<void()>& what);
  bool painting() const { return painting_; }
  void set_painting(bool on) { painting_ = on; }
  // The sheet's draw session's client while it paints (to stop it), else nullptr.
  std::atomic<dobot::DobotClient*>& sheet_client() { return sheet_client_; }
  QFutureWatcher<QString>& sheet_watcher() { return sheet_watcher_; }
  // Where Finish writes; set by the save page.
  void set_output(const QString& path) { output_ = path; }
  const QString& output() const { return output_; }
  void accept() override;  // writes the calibration, then closes; an error keeps it open
  // Asks first when probes exist (No the default); stops a sheet being painted; writes nothing.
  void reject() override;
  bool has_probes() const;
  // What Cancel asks when probes exist: a message box unless replaced (tests answer it).
  void set_confirm_cancel(std::function<bool()> ask) { confirm_cancel_ = std::move(ask); }

 signals:
  void save_failed(const QString& why);
  void saved(const QString& path);  // Finish wrote the calibration there

 private:
  void stop_painting();
  bool ask_before_cancel();
  CalibrationState state_;
  std::function<bool()> confirm_cancel_ = [this] { return ask_before_cancel(); };
  bool painting_ = false;
  std::atomic<dobot::DobotClient*> sheet_client_{nullptr};
  QFutureWatcher<QString> sheet_watcher_;
  QString output_;
};

}  // namespace suiboku::ui
