// The calibration wizard's pages on the arm: connect and home, the paper's corners, the ink
// stones, the tip's height (ui/calibration_pages.hpp).
#include <QHBoxLayout>
#include <QScrollArea>
#include <QVBoxLayout>

#include "core/base/error.hpp"
#include "core/calibration/calibration_sheet.hpp"
#include "ui/calibration_pages.hpp"
#include "ui/calibration_wizard.hpp"
#include "ui/failure_report.hpp"

namespace suiboku::ui {
namespace {

QPushButton* named_button(const QString& text, const char* name) {
  auto* b = new QPushButton(text);
  b->setObjectName(name);
  b->setFocusPolicy(Qt::NoFocus);
  return b;
}

QString point_text(const Eigen::Vector3d& p) {
  return QString("(%1, %2, %3)").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2).arg(p.z(), 0, 'f', 2);
}

}  // namespace

void CalibrationPage::lay_out_probing(QWidget* pad, std::initializer_list<QPushButton*> buttons,
                                      QWidget* report) {
  auto* row = new QHBoxLayout;
  for (QPushButton* b : buttons) row->addWidget(b);
  auto* v = new QVBoxLayout(this);
  v->addWidget(pad);
  v->addLayout(row);
  v->addWidget(report);
}

ConnectPage::ConnectPage(CalibrationWizard& w)
    : CalibrationPage(
          w, tr("Connect the arm"),
          tr("Mount the brush, lay the sheet and the two ink stones where they will stay, "
             "connect the Magician and home it.")) {
  port_ = new QLineEdit;
  port_->setObjectName("port");
  port_->setPlaceholderText("/dev/ttyUSB0");
  auto* connect_button = named_button(tr("&Connect"), "connect");
  auto* home_button = named_button(tr("&Home"), "home");
  status_ = new QLabel;
  status_->setObjectName("connect_status");
  status_->setWordWrap(true);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Port:")));
  row->addWidget(port_, 1);
  row->addWidget(connect_button);
  row->addWidget(home_button);
  auto* v = new QVBoxLayout(this);
  v->addLayout(row);
  v->addWidget(status_);
  v->addStretch();
  connect(connect_button, &QPushButton::clicked, this, &ConnectPage::connect_arm);
  connect(home_button, &QPushButton::clicked, this, &ConnectPage::home);
}

void ConnectPage::connect_arm() {
  CalibrationState& s = wizard_.state();
  if (wizard_.painting()) return;
  s.probe.reset();
  s.client.reset();
  s.link.reset();
  s.homed = false;
  const std::string port = port_->text().trimmed().toStdString();
  const QString failed = failure_of([&] {
    if (port.empty()) throw Error("name the arm's port");
    s.link = dobot::open_link(port);
    s.client = std::make_unique<dobot::DobotClient>(*s.link);
    if (!s.client->connect(s.base)) throw Error("the connection was interrupted");
    s.probe = std::make_unique<dobot::ProbeSession>(*s.client, s.base);
    status_->setText(tr("Connected to %1. Home the arm.").arg(port_->text()));
  });
  if (!failed.isEmpty()) {
    s.probe.reset();
    s.client.reset();
    s.link.reset();
    status_->setText(failed);
  }
  emit completeChanged();
}

void ConnectPage::home() {
  CalibrationState& s = wizard_.state();
  if (wizard_.with_arm(status_, [&] { s.probe->home(); })) {
    s.homed = true;
    status_->setText(tr("Homed; the tip is at %1.").arg(point_text(s.probe->at())));
  }
  emit completeChanged();
}

bool ConnectPage::isComplete() const {
  return wizard_.state().probe && wizard_.state().homed;
}

CornersPage::CornersPage(CalibrationWizard& w)
    : CalibrationPage(
          w, tr("The paper's corners"),
          tr("Jog the tip over each corner of the sheet (at least 3; all 4 is better), lower "
             "it until the bristles just touch, say so, lift it.")) {
  pad_ = new JogPad(w);
  auto* corner = named_button(tr("The tip touches a &corner"), "corner");
  auto* forget = named_button(tr("&Forget the last corner"), "forget_corner");
  report_ = new QLabel;
  report_->setObjectName("corners_report");
  report_->setWordWrap(true);
  // The list grows a line a corner: it scrolls, so the jog pad and the buttons keep their size.
  report_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  auto* scroll = new QScrollArea;
  scroll->setObjectName("corners_report_scroll");
  scroll->setWidget(report_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setMinimumHeight(3 * report_->fontMetrics().lineSpacing());
  lay_out_probing(pad_, {corner, forget}, scroll);
  connect(corner, &QPushButton::clicked, this, [this] {
    if (wizard_.with_arm(pad_->status(),
                         [&] { wizard_.state().probe->record(dobot::ProbeKind::Corner); }))
      report();
  });
  connect(forget, &QPushButton::clicked, this, [this] {
    if (wizard_.state().probe && !wizard_.state().probe->probes().corners.empty())
      wizard_.state().probe->probes().corners.pop_back();
    report();
  });
}

void CornersPage::initializePage() {
  pad_->show_position();
  pad_->setFocus();
  report();
}

void CornersPage::report() {
  plane_ok_ = false;
  const auto& corners = wizard_.state().probe->probes().corners;
  QString text;
  for (std::size_t i = 0; i < corners.size(); ++i)
    text += tr("corner %1 at %2\n").arg(i + 1).arg(point_text(corners[i]));
  if (corners.size() < 3) {
    text += tr("%n more corner(s) needed", "", static_cast<int>(3 - corners.size()));
  } else {
    text += failure_of([&] {
      const ProbedPlane p = fit_probed_plane(corners);
      text += tr("paper plane from %1 corners: largest residual %2 mm, tilt %3 deg")
                  .arg(corners.size())
                  .arg(p.max_residual_mm, 0, 'f', 3)
                  .arg(p.tilt_deg, 0, 'f', 3) +
              "\n";
      // Refused here, where the corners are probed, not three pages on.
      check_sheet_fits(probed_paper_rect(corners));
      plane_ok_ = true;
    });
  }
  report_->setText(text);
  emit completeChanged();
}

bool CornersPage::isComplete() const {
  return plane_ok_;
}

StonesPage::StonesPage(CalibrationWizard& w)
    : CalibrationPage(
          w, tr("The ink stones"),
          tr("Lower the tip onto the ink's surface over each stone's centre and say which "
             "stone it is on. A stone not probed keeps the base calibration's place.")) {
  pad_ = new JogPad(w);
  auto* light = named_button(tr("On the &light stone"), "light");
  auto* thick = named_button(tr("On the &thick stone"), "thick");
  report_ = new QLabel;
  report_->setObjectName("stones_report");
  lay_out_probing(pad_, {light, thick}, report_);
  // A pair, not a structured binding: lupdate's clang cannot capture those (translations).
  for (const auto& button :
       {std::pair{light, dobot::ProbeKind::Light}, {thick, dobot::ProbeKind::Thick}})
    connect(button.first, &QPushButton::clicked, this, [this, kind = button.second] {
      if (wizard_.with_arm(pad_->status(), [&] { wizard_.state().probe->record(kind); })) report();
    });
}

void StonesPage::initializePage() {
  pad_->show_position();
  pad_->setFocus();
  report();
}

void StonesPage::report() {
  const dobot::ProbeSession& p = *wizard_.state().probe;
  const auto line = [&](const QString& name, const std::optional<Eigen::Vector3d>& at,
                        const InkStone& base) {
    return at ? tr("%1 ink at %2").arg(name, point_text(*at))
              : tr("%1 ink: not probed (the base calibration's, at %2)")
                    .arg(name, point_text({base.centre.x(), base.centre.y(), base.surface_z_mm}));
  };
  report_->setText(line(tr("light"), p.probes().light, p.base().light) + "\n" +
                   line(tr("thick"), p.probes().thick, p.base().thick));
}

TipPage::TipPage(CalibrationWizard& w)
    : CalibrationPage(
          w, tr("The tip's height"),
          tr("Over the middle of the sheet, step the tip down 0.5 mm at a time until it "
             "touches the paper, and say so.")) {
  auto* centre = named_button(tr("Over the &centre"), "centre");
  auto* down = named_button(tr("&Down 0.5 mm"), "down");
  auto* up = named_button(tr("&Up 0.5 mm"), "up");
  auto* fine = named_button(tr("Down 0.&1 mm"), "down_fine");  // closing in after one step up
  auto* touches = named_button(tr("It &touches"), "touches");
  at_ = new QLabel;
  at_->setObjectName("tip_at");
  report_ = new QLabel;
  report_->setObjectName("tip_report");
  report_->setWordWrap(true);
  auto* row = new QHBoxLayout;
  for (QPushButton* b : {centre, down, up, fine, touches}) row->addWidget(b);
  auto* v = new QVBoxLayout(this);
  v->addLayout(row);
  v->addWidget(at_);
  v->addWidget(report_);
  const auto arm = [this](auto what) {
    return [this, what] {
      if (wizard_.with_arm(report_, [&] { what(*wizard_.state().probe); })) report();
    };
  };
  connect(centre, &QPushButton::clicked, this, arm([](dobot::ProbeSession& s) {
            // 3 mm above the corners' plane over the paper's centre
            const ProbedPlane p = fit_probed_plane(s.probes().corners);
            Eigen::Vector2d c = Eigen::Vector2d::Zero();
            for (const auto& k : s.probes().corners) c += k.head<2>();
            c /= static_cast<double>(s.probes().corners.size());
            s.go({c.x(), c.y(), p.plane.z(c) + 3.0});
          }));
  connect(down, &QPushButton::clicked, this,
          arm([](dobot::ProbeSession& s) { s.step(2, -dobot::kTipStepMm); }));
  connect(up, &QPushButton::clicked, this,
          arm([](dobot::ProbeSession& s) { s.step(2, dobot::kTipStepMm); }));
  connect(fine, &QPushButton::clicked, this, arm([](dobot::ProbeSession& s) { s.step(2, -0.1); }));
  connect(touches, &QPushButton::clicked, this,
          arm([](dobot::ProbeSession& s) { s.record(dobot::ProbeKind::Tip); }));
}

void TipPage::initializePage() {
  report();
}

void TipPage::report() {
  probes_ok_ = false;
  dobot::ProbeSession& s = *wizard_.state().probe;
  wizard_.with_arm(at_, [&] { at_->setText(tr("tip at %1").arg(point_text(s.at()))); });
  if (!s.probes().tip) {
    report_->setText(tr("The tip's touch is not probed yet."));
  } else {
    const QString failed = failure_of([&] {
      const dobot::ProbeReport r = s.report();
      report_->setText(tr("tip touched at %1: it touches the paper at z = %2 mm at its centre")
                           .arg(point_text(*s.probes().tip))
                           .arg(r.tip_at_centre_z_mm, 0, 'f', 3));
      probes_ok_ = true;
    });
    if (!failed.isEmpty()) report_->setText(failed);
  }
  emit completeChanged();
}

bool TipPage::isComplete() const {
  return probes_ok_;
}

}  // namespace suiboku::ui
