// The calibration wizard's pages after the probes: the test sheet painted, its photo measured,
// the fit shown, where to save (ui/calibration_pages.hpp).
#include <QDir>
#include <QFileDialog>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QPixmap>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "core/base/error.hpp"
#include "core/figures/calibration_plots.hpp"
#include "core/io/image_io.hpp"
#include "core/planning/robot_program.hpp"
#include "dobot/draw_session.hpp"
#include "ui/calibration_pages.hpp"
#include "ui/calibration_wizard.hpp"
#include "ui/failure_report.hpp"
#include "ui/image_convert.hpp"

namespace suiboku::ui {
namespace {

QPixmap scaled(const cv::Mat& image, int width) {
  return QPixmap::fromImage(to_qimage(image)).scaledToWidth(width, Qt::SmoothTransformation);
}

}  // namespace

SheetPage::SheetPage(CalibrationWizard& w)
    : CalibrationPage(
          w, tr("Paint the test sheet"),
          tr("One stroke per descent (paper Table I), four registration marks and the test "
             "curve, on the sheet just probed.")) {
  paint_ = new QPushButton(tr("&Paint the test sheet"));
  paint_->setObjectName("paint");
  status_ = new QLabel;
  status_->setObjectName("sheet_status");
  status_->setWordWrap(true);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  auto* v = new QVBoxLayout(this);
  v->addWidget(paint_);
  v->addWidget(progress_);
  v->addWidget(status_);
  v->addStretch();
  connect(paint_, &QPushButton::clicked, this, &SheetPage::paint);
  connect(&w.sheet_watcher(), &QFutureWatcher<QString>::finished, this, &SheetPage::painted);
}

void SheetPage::initializePage() {
  CalibrationState& s = wizard_.state();
  // A sheet painted on other probes (the user went back and probed again) no longer counts.
  if (s.sheet &&
      calibration_to_json(s.sheet->calibration) != calibration_to_json(s.probe->calibration())) {
    s.sheet.reset();
    s.measurement.reset();
    s.result.reset();
    progress_->setValue(0);
    status_->setText(tr("The probes changed since the sheet was painted: paint it again."));
  } else if (!s.sheet) {
    status_->setText(tr("Load the thick stone with ink, then paint."));
  }
  emit completeChanged();
}

void SheetPage::paint() {
  CalibrationState& s = wizard_.state();
  if (wizard_.painting() || !s.probe) return;
  RobotProgram program;
  const QString failed = failure_of([&] {
    painting_ = layout_calibration_sheet(s.probe->calibration());
    program = calibration_sheet_program(*painting_);
  });
  if (!failed.isEmpty()) {
    status_->setText(failed);
    return;
  }
  s.sheet.reset();
  journal_dir_ = std::make_unique<QTemporaryDir>();
  dobot::DrawSessionOptions o;
  o.journal = journal_dir_->filePath("sheet.journal").toStdString();
  wizard_.set_painting(true);
  paint_->setEnabled(false);
  status_->setText(tr("Painting %1 strokes…").arg(painting_->strokes.size()));
  dobot::Link* link = s.link.get();
  const Calibration c = painting_->calibration;
  wizard_.sheet_watcher().setFuture(QtConcurrent::run([this, link, program, c, o]() -> QString {
    dobot::DrawSessionEvents ev;
    ev.client_ready = [this](dobot::DobotClient& cl) { wizard_.sheet_client() = &cl; };
    ev.progress = [this](const dobot::DrawProgress& p, int, int, const Eigen::Vector3d&) {
      const int v = static_cast<int>(1000 * p.motions_done / std::max<std::size_t>(p.motions, 1));
      QMetaObject::invokeMethod(
          this, [this, v] { progress_->setValue(v); }, Qt::QueuedConnection);
    };
    dobot::DrawOutcome outcome = dobot::DrawOutcome::Stopped;
    const QString failed =
        failure_of([&] { outcome = dobot::run_draw_session(*link, program, c, o, ev).outcome; });
    wizard_.sheet_client() = nullptr;
    if (!failed.isEmpty()) return failed;
    return outcome == dobot::DrawOutcome::Finished ? QString()
                                                   : tr("stopped before the sheet was done");
  }));
}

void SheetPage::painted() {
  wizard_.set_painting(false);
  paint_->setEnabled(true);
  const QString why = wizard_.sheet_watcher().result();
  if (why.isEmpty()) {
    wizard_.state().sheet = painting_;
    progress_->setValue(1000);
    status_->setText(
        tr("The test sheet is painted. Let the ink dry, photograph the whole sheet "
           "from above, upright, all four marks in the frame."));
  } else {
    status_->setText(tr("The test sheet was not finished: %1").arg(why));
  }
  emit completeChanged();
}

bool SheetPage::isComplete() const {
  return wizard_.state().sheet && !wizard_.painting();
}

PhotoPage::PhotoPage(CalibrationWizard& w)
    : CalibrationPage(
          w, tr("The sheet's photo"),
          tr("Open the phone's photo of the sheet: its registration marks are found and each "
             "stroke's width measured.")) {
  path_ = new QLineEdit;
  path_->setObjectName("photo_path");
  auto* open = new QPushButton(tr("&Open…"));
  measure_ = new QPushButton(tr("&Measure"));
  measure_->setObjectName("measure");
  status_ = new QLabel;
  status_->setObjectName("photo_status");
  status_->setWordWrap(true);
  view_ = new QLabel;
  view_->setObjectName("marks_view");
  auto* row = new QHBoxLayout;
  row->addWidget(path_, 1);
  row->addWidget(open);
  row->addWidget(measure_);
  auto* v = new QVBoxLayout(this);
  v->addLayout(row);
  v->addWidget(status_);
  v->addWidget(view_, 1);
  connect(open, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("The sheet's photo"), path_->text(),
                                                   tr("Images (*.jpg *.jpeg *.png)"));
    if (f.isEmpty()) return;
    path_->setText(f);
    this->measure();
  });
  connect(measure_, &QPushButton::clicked, this, &PhotoPage::measure);
  connect(&watcher_, &QFutureWatcher<Measured>::finished, this, &PhotoPage::measured);
}

void PhotoPage::initializePage() {
  if (!wizard_.state().measurement) view_->clear();
  emit completeChanged();
}

namespace {

// On the worker: the photo read, measured and drawn over; an Error names the photo.
PhotoPage::Measured measure_photo(const std::string& path, const CalibrationSheet& sheet) {
  PhotoPage::Measured m;
  const QString failed = failure_of([&] {
    m.photo = read_color_image(path);
    naming_file(path, [&] {
      m.measurement = measure_sheet(m.photo, sheet);
      m.result = measured_calibration(sheet, *m.measurement);
    });
    m.overlay = marks_overlay(m.photo, *m.measurement, sheet);
  });
  if (!failed.isEmpty()) {
    m = {};
    m.error = failed.toStdString();
  }
  return m;
}

}  // namespace

void PhotoPage::measure() {
  if (watcher_.isRunning()) return;
  CalibrationState& s = wizard_.state();
  s.measurement.reset();
  s.result.reset();
  view_->clear();
  emit completeChanged();
  if (!s.sheet) {
    status_->setText(tr("paint the test sheet first"));
    return;
  }
  const QString path = path_->text().trimmed();
  status_->setText(tr("Measuring %1…").arg(path));
  measure_->setEnabled(false);
  watcher_.setFuture(QtConcurrent::run(
      [path = path.toStdString(), sheet = *s.sheet] { return measure_photo(path, sheet); }));
}

void PhotoPage::measured() {
  measure_->setEnabled(true);
  Measured m = watcher_.result();
  CalibrationState& s = wizard_.state();
  if (!m.error.empty()) {
    status_->setText(QString::fromStdString(m.error));
    emit completeChanged();
    return;
  }
  s.photo = m.photo;
  s.measurement = std::move(m.measurement);
  s.result = std::move(m.result);
  view_->setPixmap(scaled(m.overlay, 640));
  status_->setText(tr("Marks found (red), the sheet's outline (green), each stroke's widest "
                      "place (blue); perspective %1 deg.")
                       .arg(s.measurement->tilt_deg, 0, 'f', 1));
  emit completeChanged();
}

bool PhotoPage::isComplete() const {
  return wizard_.state().result.has_value();
}

FitPage::FitPage(CalibrationWizard& w)
    : CalibrationPage(
          w, tr("The fit"),
          tr("The measured widths, the line h − h_tip = w·t + b and the monotone table the "
             "planner paints by.")) {
  plot_ = new QLabel;
  plot_->setObjectName("fit_view");
  numbers_ = new QLabel;
  numbers_->setObjectName("fit_numbers");
  numbers_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  numbers_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* h = new QHBoxLayout(this);
  h->addWidget(plot_, 1);
  h->addWidget(numbers_);
}

void FitPage::initializePage() {
  const CalibrationState& s = wizard_.state();
  if (!s.measurement) return;
  const SheetMeasurement& m = *s.measurement;
  plot_->setPixmap(scaled(fit_plot(m), 520));
  QString t = tr("descent  width  residual  monotone\n");
  for (std::size_t i = 0; i < m.strokes.size(); ++i)
    t += QString("%1 %2 %3 %4\n")
             .arg(m.strokes[i].descent_mm, 7, 'f', 2)
             .arg(m.strokes[i].width_mm, 6, 'f', 2)
             .arg(m.residuals_mm[i], 9, 'f', 3)
             .arg(m.monotone[i].width_mm, 9, 'f', 2);
  t += tr("\nw = %1 mm per mm of width\nb = %2 mm\nR² = %3\n")
           .arg(m.fit.w, 0, 'f', 3)
           .arg(m.fit.b, 0, 'f', 3)
           .arg(m.fit.r2, 0, 'f', 3);
  if (s.probe)
    t += failure_of([&] {
      t += tr("tip touches the paper at z = %1 mm at its centre")
               .arg(s.probe->report().tip_at_centre_z_mm, 0, 'f', 3);
    });
  numbers_->setText(t);
}

SavePage::SavePage(CalibrationWizard& w)
    : CalibrationPage(
          w, tr("Save the calibration"),
          tr("Nothing has been written yet: Finish writes the calibration here. Pass it to "
             "the robot panel (or --calibration FILE).")) {
  setFinalPage(true);
  path_ = new QLineEdit(QDir::home().filePath("calibration.json"));
  path_->setObjectName("save_path");
  auto* browse = new QPushButton(tr("&Browse…"));
  status_ = new QLabel;
  status_->setObjectName("save_status");
  status_->setWordWrap(true);
  auto* row = new QHBoxLayout;
  row->addWidget(path_, 1);
  row->addWidget(browse);
  auto* v = new QVBoxLayout(this);
  v->addLayout(row);
  v->addWidget(status_);
  v->addStretch();
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save the calibration"), path_->text(),
                                                   tr("Calibration (*.json)"));
    if (!f.isEmpty()) path_->setText(f);
  });
  connect(path_, &QLineEdit::textChanged, this, [this](const QString& p) {
    wizard_.set_output(p.trimmed());
    emit completeChanged();
  });
  connect(&w, &CalibrationWizard::save_failed, status_, &QLabel::setText);
}

void SavePage::initializePage() {
  wizard_.set_output(path_->text().trimmed());
}

bool SavePage::isComplete() const {
  return !path_->text().trimmed().isEmpty() && wizard_.state().result.has_value();
}

}  // namespace suiboku::ui
