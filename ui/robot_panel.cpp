#include "ui/robot_panel.hpp"

#include <sys/prctl.h>

#include <csignal>

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSettings>
#include <QSignalBlocker>
#include <QStandardPaths>
#include <QtConcurrent>

#include "core/io/data_files.hpp"
#include "core/pipeline/project_program.hpp"
#include "core/planning/robot_paper.hpp"
#include "dobot/transport.hpp"
#include "ui/failure_report.hpp"
#include "ui/path_field.hpp"

namespace suiboku::ui {
namespace {

constexpr const char* kSim = "sim";
constexpr const char* kPortKey = "robot/port";  // QSettings: the port the last drawing used

QString dobot_sim_binary() {
  const QString beside = QCoreApplication::applicationDirPath() + "/dobot-sim";
  return QFileInfo::exists(beside) ? beside : QString(SUIBOKU_DOBOT_SIM_PATH);
}

// A label of `lines` wrapped lines, whatever its text: the buttons below it never move (the whole
// text is in its tooltip too).
void fix_lines(QLabel* label, int lines) {
  label->setWordWrap(true);
  label->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  label->setFixedHeight(label->fontMetrics().lineSpacing() * lines + 2 * label->margin() + 2);
  label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
}

}  // namespace

// The order, whether the handle is led for the brush's lag, and the preview as the arm paints.
void RobotPanel::add_plan_choices(QFormLayout* form) {
  order_ = new QComboBox;
  order_->addItems({tr("Travel order"), tr("Artist order")});
  form->addRow(tr("Order"), order_);
  lead_ = new QCheckBox(tr("Lead the brush for its lag"));
  lead_->setObjectName("lead");
  lead_->setChecked(true);
  lead_->setToolTip(
      tr("Move the handle ahead of the stroke by the calibrated lag, so that the "
         "bent brush's contact follows the curve"));
  form->addRow(lead_);
  physical_ = new QCheckBox(tr("Preview as the arm paints"));
  physical_->setObjectName("physical_preview");
  physical_->setToolTip(
      tr("The ink preview through the calibrated brush: its lag, its widths, "
         "on the calibrated sheet"));
  form->addRow(physical_);
  connect(physical_, &QCheckBox::toggled, this, &RobotPanel::apply_physical_preview);
  connect(lead_, &QCheckBox::toggled, this, [this] {
    program_.reset();  // a plan led otherwise
    summary_->setText(tr("Not planned"));
    update_buttons();
    apply_physical_preview();
  });
  connect(calibration_, &QLineEdit::editingFinished, this, &RobotPanel::apply_physical_preview);
}

RobotPanel::RobotPanel(Document& doc, InkPreview& preview, QWidget* parent)
    : QWidget(parent), doc_(doc), preview_(preview) {
  auto* form = new QFormLayout(this);
  add_link_rows(form);
  add_plan_choices(form);
  add_drawing_rows(form);
  connect(&doc_, &Document::strokes_changed, this, [this] {
    program_.reset();  // the plan is of strokes that changed
    summary_->setText(tr("Not planned"));
    update_buttons();
  });
  connect(&watcher_, &QFutureWatcherBase::finished, this, [this] {
    const DrawEnd end = watcher_.result();
    const QString how = describe(end);
    status_->setText(how);
    if (end.kind == DrawEnd::Kind::Failed) report_failure(this, tr("Draw"), end.error);
    preview_.set_arm(std::nullopt);
    if (end.kind != DrawEnd::Kind::Paused) stop_sim();
    update_buttons();
    emit drawing_ended(how);
  });
  refresh_ports();
  update_buttons();
}

// The port (with Refresh) and the calibration file (with a file dialog).
void RobotPanel::add_link_rows(QFormLayout* form) {
  ports_ = new QComboBox;
  ports_->setObjectName("ports");
  // A listed port, or a typed one (dobot-sim's pty, a by-id path): what draws is remembered.
  ports_->setEditable(true);
  ports_->setInsertPolicy(QComboBox::NoInsert);
  auto* refresh = new QPushButton(tr("Refresh"));
  auto* port_row = new QHBoxLayout;
  port_row->addWidget(ports_, 1);
  port_row->addWidget(refresh);
  form->addRow(tr("Port"), port_row);
  calibration_ = new PathField(QString::fromStdString(default_calibration_path()));
  calibration_->setObjectName("calibration");
  auto* browse = new QPushButton("…");
  auto* cal_row = new QHBoxLayout;
  cal_row->addWidget(calibration_, 1);
  cal_row->addWidget(browse);
  form->addRow(tr("Calibration"), cal_row);
  connect(refresh, &QPushButton::clicked, this, &RobotPanel::refresh_ports);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p =
        QFileDialog::getOpenFileName(this, tr("Calibration"), {}, tr("JSON (*.json)"));
    if (!p.isEmpty()) calibration_->setText(p);
  });
}

// Plan and its summary; Draw, Pause, Resume, Stop; the progress, the status and the paper.
void RobotPanel::add_drawing_rows(QFormLayout* form) {
  plan_ = new QPushButton(tr("Plan"));
  form->addRow(plan_);
  summary_ = new QLabel(tr("Not planned"));
  summary_->setObjectName("summary");
  fix_lines(summary_, 3);
  form->addRow(summary_);
  draw_ = new QPushButton(tr("Draw"));
  draw_->setObjectName("draw");
  pause_ = new QPushButton(tr("Pause"));
  resume_ = new QPushButton(tr("Resume"));
  resume_->setObjectName("resume");
  stop_ = new QPushButton(tr("Stop"));
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {draw_, pause_, resume_, stop_}) buttons->addWidget(b);
  form->addRow(buttons);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  form->addRow(progress_);
  status_ = new QLabel;
  status_->setObjectName("robot_status");
  fix_lines(status_, 3);
  form->addRow(status_);
  paper_view_ = new QLabel;
  paper_view_->setMinimumHeight(160);
  paper_view_->setAlignment(Qt::AlignCenter);
  form->addRow(paper_view_);
  connect(plan_, &QPushButton::clicked, this, [this] { plan(); });
  connect(draw_, &QPushButton::clicked, this, [this] { draw(false); });
  connect(resume_, &QPushButton::clicked, this, [this] { draw(true); });
  connect(pause_, &QPushButton::clicked, this, &RobotPanel::pause);
  connect(stop_, &QPushButton::clicked, this, &RobotPanel::stop);
}

RobotPanel::~RobotPanel() {
  stop();
  watcher_.waitForFinished();
  stop_sim();
}

void RobotPanel::use_calibration(const QString& path) {
  calibration_->setText(path);
  program_.reset();  // a plan of another calibration
  summary_->setText(tr("Not planned"));
  update_buttons();
  apply_physical_preview();
}

QString RobotPanel::chosen_port() const {
  const QString typed = ports_->currentText().trimmed();
  const int listed = ports_->findText(typed);
  return listed >= 0 ? ports_->itemData(listed).toString() : typed;
}

void RobotPanel::refresh_ports() {
  const QString remembered = QSettings().value(kPortKey, kSim).toString();
  ports_->clear();
  ports_->addItem(tr("Simulated Dobot"), kSim);
  guarded(
      this, tr("Listing the serial ports"),
      [&] {
        for (const dobot::PortInfo& p : dobot::list_ports())
          ports_->addItem(
              QString::fromStdString(p.name + (p.likely_magician ? "  (Dobot Magician?)" : "") +
                                     (p.description.empty() ? "" : " — " + p.description)),
              QString::fromStdString(p.name));
      },
      Report::StatusBar);
  int at = ports_->findData(remembered);
  if (at < 0) {  // a typed port the last drawing used, not listed now
    ports_->addItem(remembered, remembered);
    at = ports_->count() - 1;
  }
  ports_->setCurrentIndex(at);
}

std::filesystem::path RobotPanel::journal_path() const {
  if (!doc_.file().empty()) return doc_.file().string() + ".journal";
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return (dir + "/untitled.journal").toStdString();
}

void RobotPanel::apply_physical_preview() {
  if (!physical_->isChecked()) {
    preview_.set_physical(std::nullopt);
    return;
  }
  const bool loaded = guarded(this, tr("Preview as the arm paints"), [&] {
    calibration_data_ = load_calibration(calibration_->text().toStdString());
  });
  if (!loaded) {
    const QSignalBlocker block(physical_);
    physical_->setChecked(false);
    preview_.set_physical(std::nullopt);
    return;
  }
  preview_.set_physical(calibration_data_, lead_->isChecked());
}

// Strokes whose widths the calibration cannot paint: told under the summary (a few), and each
// in the status bar's note, so the artist sees what the arm will really paint.
void RobotPanel::show_width_warnings() {
  const auto& warnings = program_->width_warnings;
  if (warnings.empty()) return;
  const WidthLaw law = width_law(calibration_data_);
  QStringList lines;
  for (std::size_t i = 0; i < warnings.size() && i < 3; ++i)
    lines << QString::fromStdString(suiboku::describe(warnings[i], law));
  if (warnings.size() > 3)
    lines << tr("… and %n more stroke(s)", "", static_cast<int>(warnings.size() - 3));
  summary_->setText(summary_->text() + "\n" + lines.join("\n"));
  summary_->setToolTip(lines.join("\n"));
  report_note(this, tr("%n stroke(s) want widths the calibration did not measure", "",
                       static_cast<int>(warnings.size())));
}

bool RobotPanel::plan() {
  program_.reset();
  const bool planned = guarded(this, tr("Plan"), [&] {
    calibration_data_ = load_calibration(calibration_->text().toStdString());
    PlanChoices choices;
    choices.artist_order = order_->currentIndex() == 1;
    choices.lead_for_lag = lead_->isChecked();
    program_ =
        plan_program(doc_.strokes(), calibration_data_, program_options(doc_.project(), choices));
    const ProgramSummary& s = program_->summary;
    summary_->setText(tr("%1 strokes, %2 dips, drawn %3 mm, travel %4 mm, about %5 s")
                          .arg(s.strokes)
                          .arg(s.dips)
                          .arg(s.drawn_mm, 0, 'f', 0)
                          .arg(s.travel_mm, 0, 'f', 0)
                          .arg(s.time_s, 0, 'f', 0));
    show_width_warnings();
    if (const auto r = dobot::resumable_drawing(journal_path(), *program_))
      status_->setText(tr("An unfinished drawing of this plan: %1 of %2 strokes done — Resume "
                          "continues it")
                           .arg(r->strokes_done)
                           .arg(r->strokes));
  });
  if (!planned) {
    program_.reset();
    summary_->setText(tr("Refused: see the message"));
  }
  update_buttons();
  return program_.has_value();
}

bool RobotPanel::start_sim(QString& port) {
  if (sim_ && sim_->state() == QProcess::Running) {
    port = sim_dir_->filePath("port");
    return true;
  }
  sim_dir_ = std::make_unique<QTemporaryDir>();
  sim_ = std::make_unique<QProcess>();
  // Should this process end without its destructors (main's watchdog), the simulated arm ends
  // too, writing its paper on SIGTERM as on a normal stop.
  sim_->setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGTERM); });
  sim_->start(
      dobot_sim_binary(),
      {"--link", sim_dir_->filePath("port"), "--paper", sim_dir_->filePath("paper.png"),
       "--time-scale", QString::number(sim_time_scale_), "--calibration", calibration_->text()});
  if (!sim_->waitForStarted(5000) || !sim_->waitForReadyRead(5000)) {
    status_->setText("dobot-sim did not start: " + sim_->errorString());
    sim_.reset();
    return false;
  }
  port = sim_dir_->filePath("port");
  return true;
}

void RobotPanel::stop_sim() {
  if (!sim_) return;
  sim_->terminate();  // SIGTERM: it writes the paper
  sim_->waitForFinished(10000);
  sim_paper_ = QImage(sim_dir_->filePath("paper.png"));
  if (!sim_paper_.isNull())
    paper_view_->setPixmap(QPixmap::fromImage(sim_paper_)
                               .scaled(320, 320, Qt::KeepAspectRatio, Qt::SmoothTransformation));
  sim_.reset();
}

void RobotPanel::draw(bool resume) {
  if (drawing()) return;
  if (!program_ && !plan()) return;
  QString port = chosen_port();
  if (port.isEmpty()) {
    report_failure(this, tr("Draw"), tr("name the arm's port"));
    return;
  }
  QSettings().setValue(kPortKey, port);
  if (port == kSim && !start_sim(port)) return;
  dobot::DrawSessionOptions o;
  o.journal = journal_path();
  o.resume = resume;
  const RobotProgram program = *program_;
  const Calibration c = calibration_data_;
  stop_asked_ = false;
  status_->setText(resume ? tr("Resuming…") : tr("Drawing…"));
  // Right from the start: a resume continues from the strokes already drawn.
  const auto left = resume ? dobot::resumable_drawing(o.journal, program) : std::nullopt;
  progress_->setValue(left ? 1000 * left->strokes_done / std::max(left->strokes, 1) : 0);
  watcher_.setFuture(QtConcurrent::run([this, port, o, program, c]() -> DrawEnd {
    dobot::DrawSessionEvents ev;
    ev.client_ready = [this](dobot::DobotClient& cl) {
      client_ = &cl;
      if (stop_asked_) cl.emergency_stop();  // a stop that came before the client
    };
    ev.note = [this](const std::string& n) {
      QMetaObject::invokeMethod(
          this, [this, n] { status_->setText(QString::fromStdString(n)); }, Qt::QueuedConnection);
    };
    ev.progress = [this](const dobot::DrawProgress& p, int done, int strokes,
                         const Eigen::Vector3d& arm) {
      QMetaObject::invokeMethod(
          this, [=, this] { show_progress(p, done, strokes, arm); }, Qt::QueuedConnection);
    };
    dobot::DrawSessionResult r;
    const QString failed = failure_of([&] {
      const auto link = dobot::open_link(port.toStdString());
      r = dobot::run_draw_session(*link, program, c, o, ev);
    });
    client_ = nullptr;
    using Kind = DrawEnd::Kind;
    if (!failed.isEmpty()) return DrawEnd{Kind::Failed, 0, 0, failed};
    if (r.already_complete) return DrawEnd{Kind::AlreadyComplete, 0, 0, {}};
    const Kind kind = r.outcome == dobot::DrawOutcome::Finished ? Kind::Finished
                      : r.outcome == dobot::DrawOutcome::Paused ? Kind::Paused
                                                                : Kind::Stopped;
    return DrawEnd{kind, r.strokes_done, r.strokes, {}};
  }));
  update_buttons();
}

QString RobotPanel::describe(const DrawEnd& end) {
  switch (end.kind) {
    case DrawEnd::Kind::AlreadyComplete:
      return tr("already complete");
    case DrawEnd::Kind::Finished:
      return tr("finished: %1 strokes drawn").arg(end.strokes);
    case DrawEnd::Kind::Paused:
      return tr("paused after %1 of %2 strokes").arg(end.done).arg(end.strokes);
    case DrawEnd::Kind::Stopped:
      return tr("stopped after %1 of %2 strokes").arg(end.done).arg(end.strokes);
    case DrawEnd::Kind::Failed:
      break;
  }
  return tr("failed: %1").arg(end.error);
}

void RobotPanel::pause() {
  if (auto* c = client_.load()) c->request_pause();
}

void RobotPanel::stop() {
  stop_asked_ = true;
  if (auto* c = client_.load()) c->emergency_stop();
}

void RobotPanel::show_progress(const dobot::DrawProgress& p, int done, int strokes,
                               const Eigen::Vector3d& arm) {
  // Strokes of the whole program (a resumed session's motions count only what is left).
  progress_->setValue(1000 * done / std::max(strokes, 1));
  status_->setText(tr("%1 of %2 strokes, about %3 s left")
                       .arg(done)
                       .arg(strokes)
                       .arg(static_cast<int>(std::ceil(p.estimated_left_s))));
  if (!program_) return;
  if (preview_.physical()) {  // the preview is the calibrated sheet itself
    const Eigen::Vector2f mm = robot_to_paper_mm(arm.head<2>(), calibration_data_);
    preview_.set_arm(QPointF(mm.x(), mm.y()));
    return;
  }
  // The arm over the preview: robot → image pixels (the plan's map, inverted) → the paper.
  const Eigen::Vector2f px = program_->image_map.unmap(arm.head<2>()).cast<float>();
  const Project& pr = doc_.project();
  const Eigen::Vector2f mm =
      fit_frame_to_paper(painting_frame(pr.strokes, pr.camera.width, pr.camera.height),
                         pr.painting.paper)
          .map(px);
  preview_.set_arm(QPointF(mm.x(), mm.y()));
}

void RobotPanel::update_buttons() {
  const bool busy = drawing();
  plan_->setEnabled(!busy);
  draw_->setEnabled(!busy && !doc_.strokes().strokes.empty());
  pause_->setEnabled(busy);
  stop_->setEnabled(busy);
  resume_->setEnabled(!busy && program_ && dobot::resumable_drawing(journal_path(), *program_));
}

}  // namespace suiboku::ui
