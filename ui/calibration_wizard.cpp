#include "ui/calibration_wizard.hpp"

#include <QMessageBox>

#include "core/base/error.hpp"
#include "core/io/atomic_file.hpp"
#include "ui/calibration_pages.hpp"
#include "ui/failure_report.hpp"

namespace suiboku::ui {

CalibrationWizard::CalibrationWizard(const std::filesystem::path& base, QWidget* parent)
    : QWizard(parent) {
  setWindowTitle(tr("Calibrate the arm"));
  setObjectName("calibration_wizard");
  setOption(QWizard::NoBackButtonOnStartPage);
  state_.base = load_calibration(base);
  setPage(Connect, new ConnectPage(*this));
  setPage(Corners, new CornersPage(*this));
  setPage(Stones, new StonesPage(*this));
  setPage(Tip, new TipPage(*this));
  setPage(Sheet, new SheetPage(*this));
  setPage(Photo, new PhotoPage(*this));
  setPage(Fit, new FitPage(*this));
  setPage(Save, new SavePage(*this));
}

CalibrationWizard::~CalibrationWizard() {
  stop_painting();
}

void CalibrationWizard::stop_painting() {
  if (!sheet_watcher_.isRunning()) return;
  if (dobot::DobotClient* c = sheet_client_.load()) c->emergency_stop();
  sheet_watcher_.waitForFinished();
}

bool CalibrationWizard::with_arm(QLabel* status, const std::function<void()>& what) {
  if (painting_) {
    status->setText(tr("The test sheet is being painted: wait until it is done."));
    return false;
  }
  if (!state_.probe) {
    status->setText(tr("Not connected: go back and connect the arm."));
    return false;
  }
  const QString failed = failure_of(what);
  if (!failed.isEmpty()) status->setText(failed);
  return failed.isEmpty();
}

void CalibrationWizard::accept() {
  if (!state_.result || output_.isEmpty()) {
    emit save_failed(tr("Nothing measured yet: nothing written."));
    return;
  }
  const QString failed = failure_of(
      [&] { write_file_atomically(output_.toStdString(), calibration_to_json(*state_.result)); });
  if (!failed.isEmpty()) {
    emit save_failed(failed);
    return;
  }
  emit saved(output_);
  QWizard::accept();
}

void CalibrationWizard::reject() {
  if (has_probes() && !confirm_cancel_()) return;
  stop_painting();
  QWizard::reject();
}

bool CalibrationWizard::has_probes() const {
  if (!state_.probe) return false;
  const Probes& p = state_.probe->probes();
  return !p.corners.empty() || p.tip || p.light || p.thick;
}

bool CalibrationWizard::ask_before_cancel() {
  QMessageBox box(QMessageBox::Question, tr("Cancel the calibration"),
                  tr("The probes made so far are lost. Cancel the calibration?"),
                  QMessageBox::Yes | QMessageBox::No, this);
  box.setObjectName("cancel_calibration");
  box.setDefaultButton(QMessageBox::No);
  box.setEscapeButton(QMessageBox::No);
  return box.exec() == QMessageBox::Yes;
}

}  // namespace suiboku::ui
