// The calibration wizard's pages (ui/calibration_wizard.hpp). Each keeps what it holds when the
// user goes back (cleanupPage does nothing) and refreshes what it shows from the earlier pages'
// results when entered. Widgets carry object names for the tests.
#pragma once

#include <QFutureWatcher>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QWizardPage>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>

#include "core/calibration/calibration_sheet.hpp"
#include "core/calibration/sheet_measure.hpp"
#include "core/robot/calibration.hpp"
#include "ui/calibration_jog_pad.hpp"

namespace suiboku::ui {

class CalibrationWizard;

// A page that keeps its values on Back.
class CalibrationPage : public QWizardPage {
  Q_OBJECT

 public:
  CalibrationPage(CalibrationWizard& w, const QString& title, const QString& subtitle)
      : wizard_(w) {
    setTitle(title);
    setSubTitle(subtitle);
  }
  void cleanupPage() override {}

 protected:
  // The probing pages' layout: the jog pad, a row of `buttons` under it, the report under them.
  void lay_out_probing(QWidget* pad, std::initializer_list<QPushButton*> buttons, QWidget* report);
  CalibrationWizard& wizard_;
};

class ConnectPage : public CalibrationPage {
  Q_OBJECT

 public:
  explicit ConnectPage(CalibrationWizard& w);
  bool isComplete() const override;

 private:
  void connect_arm();
  void home();
  QLineEdit* port_;
  QLabel* status_;
};

class CornersPage : public CalibrationPage {
  Q_OBJECT

 public:
  explicit CornersPage(CalibrationWizard& w);
  void initializePage() override;
  bool isComplete() const override;

 private:
  void report();
  JogPad* pad_;
  QLabel* report_;
  bool plane_ok_ = false;
};

class StonesPage : public CalibrationPage {
  Q_OBJECT

 public:
  explicit StonesPage(CalibrationWizard& w);
  void initializePage() override;

 private:
  void report();
  JogPad* pad_;
  QLabel* report_;
};

class TipPage : public CalibrationPage {
  Q_OBJECT

 public:
  explicit TipPage(CalibrationWizard& w);
  void initializePage() override;
  bool isComplete() const override;

 private:
  void report();
  QLabel *at_, *report_;
  bool probes_ok_ = false;
};

class SheetPage : public CalibrationPage {
  Q_OBJECT

 public:
  explicit SheetPage(CalibrationWizard& w);
  void initializePage() override;
  bool isComplete() const override;

 private:
  void paint();
  void painted();
  QLabel* status_;
  QProgressBar* progress_;
  QPushButton* paint_;
  std::unique_ptr<QTemporaryDir> journal_dir_;  // the draw session's journal, not the user's
  std::optional<CalibrationSheet> painting_;
};

// The photo is read and measured on a worker (a phone's 12 MP photo takes most of a second):
// the page stays live, Measure is off until the result is shown.
class PhotoPage : public CalibrationPage {
  Q_OBJECT

 public:
  explicit PhotoPage(CalibrationWizard& w);
  void initializePage() override;
  bool isComplete() const override;

  struct Measured {  // what the worker hands back
    cv::Mat photo, overlay;
    std::optional<SheetMeasurement> measurement;
    std::optional<Calibration> result;
    std::string error;
  };

 private:
  void measure();
  void measured();
  QLineEdit* path_;
  QPushButton* measure_;
  QLabel *status_, *view_;
  QFutureWatcher<Measured> watcher_;
};

class FitPage : public CalibrationPage {
  Q_OBJECT

 public:
  explicit FitPage(CalibrationWizard& w);
  void initializePage() override;

 private:
  QLabel *plot_, *numbers_;
};

class SavePage : public CalibrationPage {
  Q_OBJECT

 public:
  explicit SavePage(CalibrationWizard& w);
  void initializePage() override;
  bool isComplete() const override;

 private:
  QLineEdit* path_;
  QLabel* status_;
};

}  // namespace suiboku::ui
