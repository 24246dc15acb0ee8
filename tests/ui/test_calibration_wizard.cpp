// The calibration wizard (ui/calibration_wizard.hpp) against dobot-sim with a hidden brush (the
// CLI round trip's: slope +30 %, tip 3 mm higher, paper tilted 1°): every page driven as a user
// would — the jog pad by its keys, the tip stepped down until it touches, the sheet painted, the
// simulator's phone photo opened — to Finish; the file exists only after Finish and recovers
// w, b and the tip height within the CLI round trip's tolerances (5 %, 0.3 mm). Back keeps what a
// page held; Cancel writes nothing. With SUIBOKU_WIZARD_SCREENSHOTS=DIR it also saves offscreen
// grabs of the photo and fit pages (docs/images/calibration_wizard_*.png).
#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/io/data_files.hpp"
#include "core/robot/calibration.hpp"
#include "tests/support/sim_process.hpp"
#include "tests/support/temp_dir.hpp"
#include "ui/calibration_jog_pad.hpp"
#include "ui/calibration_wizard.hpp"

using namespace suiboku;
using namespace suiboku::ui;

namespace {

constexpr double kW = 1.178 * 1.3, kB = -0.801, kTip = 3.0, kTiltDeg = 1.0;

std::string hidden_brush() {
  nlohmann::json table = nlohmann::json::array();
  for (double d = 0.0; d <= 24.0; d += 2.0) table.push_back({d, std::max((d - kB) / kW, 0.0)});
  return nlohmann::json{{"suiboku_brush", 1},
                        {"width_table", table},
                        {"tip_mm", kTip},
                        {"paper", {{"z_mm", -20.0}, {"tilt_x_deg", kTiltDeg}}}}
      .dump();
}

// Where the hidden tip touches the paper (the sheet's centre is (230, 0)).
double touch_z(double x) {
  return -20.0 + kTip + std::tan(kTiltDeg * M_PI / 180.0) * (x - 230.0);
}

template <class T>
T* child(QWidget* w, const char* name) {
  T* c = w->findChild<T*>(name);
  if (!c) qFatal("no widget %s", name);
  return c;
}

}  // namespace

class CalibrationWizardTest : public QObject {
  Q_OBJECT

 private:
  QAbstractButton* next(CalibrationWizard& w) { return w.button(QWizard::NextButton); }
  JogPad* pad(CalibrationWizard& w) {
    for (JogPad* p : w.currentPage()->findChildren<JogPad*>()) return p;
    qFatal("no jog pad on this page");
  }
  // The keys a user would press: the step (10, 1 or 0.1 mm) chosen on the pad, ↑ ↓ for x, ← →
  // for y, Page Up / Page Down for z, until the tip is within 0.05 mm of `target` on `axis`.
  void jog_axis(CalibrationWizard& w, int axis, double target) {
    JogPad* p = pad(w);
    const Qt::Key keys[3][2] = {{Qt::Key_Up, Qt::Key_Down},
                                {Qt::Key_Left, Qt::Key_Right},
                                {Qt::Key_PageUp, Qt::Key_PageDown}};
    for (const auto& [name, mm] :
         {std::pair{"step_10", 10.0}, {"step_1", 1.0}, {"step_0.1", 0.1}}) {
      child<QRadioButton>(p, name)->click();
      const double delta = target - w.state().probe->at()[axis];
      const long n = mm < 1.0 ? std::lround(std::abs(delta) / mm)
                              : static_cast<long>(std::abs(delta) / mm + 1e-9);
      for (long k = 0; k < n; ++k) QTest::keyClick(p, keys[axis][delta > 0 ? 0 : 1]);
    }
    QVERIFY2(std::abs(w.state().probe->at()[axis] - target) < 0.051,
             qPrintable(child<QLabel>(p, "position")->text()));
  }
  // Up to z = high, over to (x, y), down to z.
  void jog_to(CalibrationWizard& w, double x, double y, double z, double high) {
    jog_axis(w, 2, std::max(high, w.state().probe->at().z()));
    jog_axis(w, 0, x);
    jog_axis(w, 1, y);
    jog_axis(w, 2, z);
  }
  void click(CalibrationWizard& w, const char* name) { child<QPushButton>(&w, name)->click(); }
  void connect_and_home(CalibrationWizard& w, const std::string& port) {
    QCOMPARE(w.currentId(), int(CalibrationWizard::Connect));
    QVERIFY(!next(w)->isEnabled());
    child<QLineEdit>(&w, "port")->setText(QString::fromStdString(port));
    click(w, "connect");
    QVERIFY2(!next(w)->isEnabled(), "not homed yet");
    click(w, "home");
    QVERIFY2(next(w)->isEnabled(), qPrintable(child<QLabel>(&w, "connect_status")->text()));
  }
  void grab(CalibrationWizard& w, const char* name) {
    const QByteArray dir = qgetenv("SUIBOKU_WIZARD_SCREENSHOTS");
    if (!dir.isEmpty()) QVERIFY(w.grab().save(QDir(dir).filePath(name)));
  }

 private slots:
  void drivesEveryPageToASavedCalibration();
  void cancelWritesNothing();
  void theCornersPageKeepsItsButtonsAndRefusesASmallSheetAtOnce();
};

void CalibrationWizardTest::drivesEveryPageToASavedCalibration() {
  test::TempDir dir;
  qputenv("HOME", dir.path().c_str());  // the save page's default lies here
  const std::string photo = dir.file("photo.jpg").string(), out = dir.file("cal.json").string();
  auto sim = std::make_unique<test::SimProcess>(
      SUIBOKU_DOBOT_SIM,
      std::vector<std::string>{"--brush", dir.write("brush.json", hidden_brush()).string(),
                               "--time-scale", "20", "--photo", photo});
  QVERIFY(!sim->port().empty());
  CalibrationWizard w(default_calibration_path());
  w.resize(1000, 760);
  w.show();
  connect_and_home(w, sim->port());
  next(w)->click();
  // Back keeps the port and the connection; forward again.
  w.back();
  QCOMPARE(child<QLineEdit>(&w, "port")->text(), QString::fromStdString(sim->port()));
  QVERIFY(next(w)->isEnabled());
  next(w)->click();
  // The corners, each jogged onto with the keys until the tip touches.
  QCOMPARE(w.currentId(), int(CalibrationWizard::Corners));
  for (const auto& [x, y] :
       {std::pair{180.0, -60.0}, {280.0, -60.0}, {280.0, 60.0}, {180.0, 60.0}}) {
    QVERIFY(!next(w)->isEnabled() || w.state().probe->probes().corners.size() >= 3);
    jog_to(w, x, y, touch_z(x), touch_z(x) + 10.0);
    click(w, "corner");
  }
  const QString corners = child<QLabel>(&w, "corners_report")->text();
  QVERIFY2(corners.contains("paper plane from 4 corners"), qPrintable(corners));
  const double tilt = corners.section("tilt ", 1).section(' ', 0, 0).toDouble();
  QVERIFY2(std::abs(tilt - kTiltDeg) < 0.1, qPrintable(corners));
  QVERIFY(next(w)->isEnabled());
  next(w)->click();
  // Back on the stones page: the corners are kept.
  w.back();
  QCOMPARE(w.state().probe->probes().corners.size(), std::size_t(4));
  QVERIFY(child<QLabel>(&w, "corners_report")->text().contains("corner 4 at"));
  next(w)->click();
  QCOMPARE(w.currentId(), int(CalibrationWizard::Stones));
  jog_to(w, 205.0, 110.0, -15.0, -5.0);
  click(w, "light");
  jog_to(w, 255.0, 110.0, -15.0, -5.0);
  click(w, "thick");
  QVERIFY(child<QLabel>(&w, "stones_report")->text().contains("thick ink at (255.00, 110.00"));
  next(w)->click();
  // The tip: over the centre, down 0.5 mm until it touches, up one, down 0.1 mm until it does.
  QCOMPARE(w.currentId(), int(CalibrationWizard::Tip));
  QVERIFY(!next(w)->isEnabled());
  click(w, "centre");
  const double touch = touch_z(w.state().probe->at().x());
  for (int k = 0; k < 20 && w.state().probe->at().z() > touch; ++k) click(w, "down");
  click(w, "up");
  for (int k = 0; k < 10 && w.state().probe->at().z() > touch + 1e-9; ++k) click(w, "down_fine");
  click(w, "touches");
  QVERIFY2(next(w)->isEnabled(), qPrintable(child<QLabel>(&w, "tip_report")->text()));
  next(w)->click();
  // The sheet, painted off the UI thread.
  QCOMPARE(w.currentId(), int(CalibrationWizard::Sheet));
  QVERIFY(!next(w)->isEnabled());
  click(w, "paint");
  QVERIFY(w.painting());
  QTRY_VERIFY_WITH_TIMEOUT(!w.painting(), 300000);
  QVERIFY2(next(w)->isEnabled(), qPrintable(child<QLabel>(&w, "sheet_status")->text()));
  QVERIFY(sim->stop() == 0);  // the simulator writes its "phone photo" as it ends
  sim.reset();
  next(w)->click();
  // The photo, measured, the marks drawn over it.
  QCOMPARE(w.currentId(), int(CalibrationWizard::Photo));
  QVERIFY(!next(w)->isEnabled());
  // A photo that is not there: the worker's error names it, and Next stays off.
  const std::string missing = dir.file("no-such-photo.jpg").string();
  child<QLineEdit>(&w, "photo_path")->setText(QString::fromStdString(missing));
  click(w, "measure");
  QTRY_VERIFY_WITH_TIMEOUT(child<QPushButton>(&w, "measure")->isEnabled(), 30000);
  QVERIFY2(child<QLabel>(&w, "photo_status")->text().contains(QString::fromStdString(missing)),
           qPrintable(child<QLabel>(&w, "photo_status")->text()));
  QVERIFY(!next(w)->isEnabled());
  child<QLineEdit>(&w, "photo_path")->setText(QString::fromStdString(photo));
  click(w, "measure");
  // Measured on a worker: the page says so and Measure is off until the result is shown.
  QVERIFY(child<QLabel>(&w, "photo_status")->text().startsWith("Measuring"));
  QVERIFY(!child<QPushButton>(&w, "measure")->isEnabled());
  QTRY_VERIFY_WITH_TIMEOUT(child<QPushButton>(&w, "measure")->isEnabled(), 30000);
  QVERIFY2(next(w)->isEnabled(), qPrintable(child<QLabel>(&w, "photo_status")->text()));
  QVERIFY(!child<QLabel>(&w, "marks_view")->pixmap().isNull());
  grab(w, "calibration_wizard_photo.png");
  // Back to the sheet and forward: the sheet and the measurement are kept.
  w.back();
  QVERIFY(next(w)->isEnabled());
  next(w)->click();
  QVERIFY(next(w)->isEnabled());
  next(w)->click();
  QCOMPARE(w.currentId(), int(CalibrationWizard::Fit));
  QVERIFY(child<QLabel>(&w, "fit_numbers")->text().contains("w = "));
  QVERIFY(!child<QLabel>(&w, "fit_view")->pixmap().isNull());
  grab(w, "calibration_wizard_fit.png");
  next(w)->click();
  QCOMPARE(w.currentId(), int(CalibrationWizard::Save));
  child<QLineEdit>(&w, "save_path")->setText(QString::fromStdString(out));
  // Nothing written before Finish: not the file, not the default in HOME.
  QVERIFY(!std::filesystem::exists(out));
  QVERIFY(!std::filesystem::exists(dir.file("calibration.json")));
  QSignalSpy saved(&w, &CalibrationWizard::saved);  // what the main window offers the robot panel
  w.button(QWizard::FinishButton)->click();
  QCOMPARE(saved.count(), 1);
  QCOMPARE(saved[0][0].toString(), QString::fromStdString(out));
  QVERIFY2(std::filesystem::exists(out), qPrintable(child<QLabel>(&w, "save_status")->text()));
  QCOMPARE(w.result(), int(QDialog::Accepted));
  const Calibration c = load_calibration(out);
  const DescentFit fit = fit_descent(c.descent_table);
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  const double tip_error = plane.z({230.0, 0.0}) - touch_z(230.0);
  qInfo(
      "recovered w = %.4f (hidden %.4f), b = %.4f, referred to the true touch plane %.4f "
      "(hidden %.4f); monotone table of %zu entries",
      fit.w, kW, fit.b, fit.b - tip_error, kB, c.monotone_table.size());
  QVERIFY(std::abs(fit.w - kW) <= 0.05 * kW);
  QVERIFY(std::abs(fit.b - tip_error - kB) <= 0.05 * std::abs(kB));
  QVERIFY(c.monotone_table.size() >= 2);
  for (const double x : {180.0, 230.0, 280.0}) {
    qInfo("tip touch at x = %.0f: %.3f mm (hidden %.3f)", x, plane.z({x, 0.0}), touch_z(x));
    QVERIFY(std::abs(plane.z({x, 0.0}) - touch_z(x)) <= 0.3);
  }
}

void CalibrationWizardTest::cancelWritesNothing() {
  test::TempDir dir;
  qputenv("HOME", dir.path().c_str());
  test::SimProcess sim(SUIBOKU_DOBOT_SIM, {"--time-scale", "20"});
  QVERIFY(!sim.port().empty());
  CalibrationWizard w(default_calibration_path());
  w.show();
  connect_and_home(w, sim.port());
  next(w)->click();
  QTest::keyClick(pad(w), Qt::Key_PageDown);
  click(w, "corner");
  QVERIFY(child<QLabel>(&w, "corners_report")->text().contains("corner 1 at"));
  // Two more corners, the third 10 mm higher than the others 10 mm away: refused as the CLI
  // refuses it (the plane's tilt named), and Next stays disabled.
  child<QRadioButton>(pad(w), "step_10")->click();
  QTest::keyClick(pad(w), Qt::Key_Left);
  click(w, "corner");
  QTest::keyClick(pad(w), Qt::Key_Up);
  QTest::keyClick(pad(w), Qt::Key_PageUp);
  click(w, "corner");
  const QString refused = child<QLabel>(&w, "corners_report")->text();
  QVERIFY2(refused.contains("paper corners: the plane through them tilts"), qPrintable(refused));
  QVERIFY(!next(w)->isEnabled());
  // Cancel asks first, since there are probes: No keeps the wizard and the probes, Yes ends it.
  int asked = 0;
  bool answer = false;
  w.set_confirm_cancel([&] {
    ++asked;
    return answer;
  });
  w.button(QWizard::CancelButton)->click();
  QCOMPARE(asked, 1);
  QVERIFY(w.isVisible());
  QCOMPARE(w.state().probe->probes().corners.size(), std::size_t(3));
  answer = true;
  w.button(QWizard::CancelButton)->click();
  QCOMPARE(asked, 2);
  QCOMPARE(w.result(), int(QDialog::Rejected));
  for (const auto& f : std::filesystem::recursive_directory_iterator(dir.path()))
    QVERIFY2(f.path().extension() != ".json", f.path().c_str());
}

// At 1000 × 640 with six corners probed the page's buttons keep their size (the list of corners
// scrolls), and corners that span less than the test sheet needs are refused on this page.
void CalibrationWizardTest::theCornersPageKeepsItsButtonsAndRefusesASmallSheetAtOnce() {
  test::SimProcess sim(SUIBOKU_DOBOT_SIM, {"--time-scale", "20"});
  QVERIFY(!sim.port().empty());
  CalibrationWizard w(default_calibration_path());
  w.resize(1000, 640);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  connect_and_home(w, sim.port());
  next(w)->click();
  QCOMPARE(w.currentId(), int(CalibrationWizard::Corners));
  const PaperPlane plane = fit_paper_plane(w.state().base.paper_probes);
  const auto touch = [&](double x, double y) {
    w.state().probe->go({x, y, plane.z({x, y}) + 5.0});
    w.state().probe->go({x, y, plane.z({x, y})});
    click(w, "corner");
    w.state().probe->go({x, y, plane.z({x, y}) + 5.0});
  };
  // A 60 × 60 mm square: a plane, but no room for the 80 × 80 mm sheet.
  for (const auto& [x, y] : {std::pair{200.0, -30.0}, {260.0, -30.0}, {260.0, 30.0}}) touch(x, y);
  const QString small = child<QLabel>(&w, "corners_report")->text();
  QVERIFY2(small.contains("needs a paper of at least 80 × 80 mm; the corners span 60.00 × 60.00"),
           qPrintable(small));
  QVERIFY(!next(w)->isEnabled());
  // Three more, the sheet's real corners: 120 × 100 mm, accepted.
  for (const auto& [x, y] : {std::pair{180.0, -60.0}, {280.0, -60.0}, {280.0, 60.0}}) touch(x, y);
  QCOMPARE(w.state().probe->probes().corners.size(), std::size_t(6));
  QVERIFY2(next(w)->isEnabled(), qPrintable(child<QLabel>(&w, "corners_report")->text()));
  QCoreApplication::processEvents();
  int buttons = 0;
  for (QAbstractButton* b : w.currentPage()->findChildren<QAbstractButton*>()) {
    if (!b->isVisible()) continue;
    ++buttons;
    QVERIFY2(b->height() >= b->sizeHint().height(),
             qPrintable(QString("%1: %2 px high, needs %3")
                            .arg(b->objectName().isEmpty() ? b->text() : b->objectName())
                            .arg(b->height())
                            .arg(b->sizeHint().height())));
  }
  QVERIFY(buttons >= 8);  // the jog pad's and the page's own
  w.set_confirm_cancel([] { return true; });
}

QTEST_MAIN(CalibrationWizardTest)
#include "test_calibration_wizard.moc"
