// The real widgets on the offscreen platform (QtTest): open the bunny, extract, edit with
// synthesized mouse events, sliders, undo / redo back to the exact states, save and reopen,
// export, autosave and recovery.
#include <QComboBox>
#include <QDropEvent>
#include <QMimeData>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "core/pipeline/project.hpp"
#include "ui/main_window.hpp"

using namespace suiboku;
using namespace suiboku::ui;

namespace {

const Stroke* find(const StrokeSet& s, std::uint64_t id) {
  for (const Stroke& k : s.strokes)
    if (k.id == id) return &k;
  return nullptr;
}

// A point well inside a stroke, where no other stroke passes within `clear` px.
std::optional<Eigen::Vector2f> clear_point(const StrokeSet& set, const Stroke& s, float clear) {
  for (std::size_t i = s.shape.points.size() / 4; i < 3 * s.shape.points.size() / 4; ++i) {
    const Eigen::Vector2f p = s.shape.points[i];
    bool alone = true;
    for (const Stroke& o : set.strokes)
      if (o.id != s.id)
        for (const auto& q : o.shape.points) alone &= (q - p).norm() > clear;
    if (alone) return p;
  }
  return std::nullopt;
}

// The top-left corner of a 160 × 80 px box no line of the painting comes within 12 px of.
Eigen::Vector2f empty_box(const Project& p) {
  for (float y = 12; y + 92 < p.camera.height; y += 16)
    for (float x = 12; x + 172 < p.camera.width; x += 16) {
      bool empty = true;
      const auto check = [&](const Eigen::Vector2f& q) {
        empty &= !(q.x() > x - 12 && q.x() < x + 172 && q.y() > y - 12 && q.y() < y + 92);
      };
      for (const Polyline2D& l : p.polylines)
        for (const auto& q : l.points) check(q);
      for (const Stroke& k : p.strokes.strokes)
        for (const auto& q : k.shape.points) check(q);
      if (empty) return {x, y};
    }
  return {0, 0};
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> w_;

  void click(const Eigen::Vector2f& image_px) {
    QTest::mouseClick(w_->canvas(), Qt::LeftButton, {},
                      w_->canvas()->to_widget(image_px).toPoint());
  }
  void use(Tool t) { w_->tool_action(t)->trigger(); }
  const StrokeSet& strokes() { return w_->document().strokes(); }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("SuibokuTest");
    QCoreApplication::setApplicationName("suiboku-test");
    w_ = std::make_unique<MainWindow>();
    w_->resize(1500, 900);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
  }

  void extractsTheBunnyInTheBackground() {
    QSignalSpy done(w_->extract_job(), &ExtractJob::done);
    QSignalSpy progress(w_->extract_job(), &ExtractJob::progress);
    QVERIFY(w_->open_path(SUIBOKU_MODELS_DIR "/bunny.ply", true));
    QVERIFY(w_->extract_job()->running());
    QVERIFY(done.wait(180000));
    QVERIFY(progress.count() >= 5);  // stage by stage
    QVERIFY(strokes().strokes.size() > 20);
    QVERIFY(strokes().num_picked() > 10);
    QVERIFY(!w_->document().layers().shaded.empty());
    QVERIFY(w_->document().can_split());
    QVERIFY(!w_->preview()->image().isNull());
  }

  void extractCanBeCancelled() {
    QSignalSpy cancelled(w_->extract_job(), &ExtractJob::cancelled);
    const StrokeSet before = strokes();
    w_->extract();
    QVERIFY(w_->extract_job()->running());
    w_->extract_job()->cancel();
    QVERIFY(cancelled.wait(60000));
    QVERIFY(strokes() == before);  // the painting is untouched
  }

  void orbitsTheModelAndExtractsTheNewView() {
    ModelView* m = w_->model_view();
    QVERIFY(m->has_mesh());
    const double az = m->view().azimuth_deg;
    const QPoint c = m->rect().center();
    QTest::mousePress(m, Qt::LeftButton, {}, c);
    QTest::mouseMove(m, c + QPoint(40, 0));
    QTest::mouseMove(m, c + QPoint(80, 10));
    QTest::mouseRelease(m, Qt::LeftButton, {}, c + QPoint(80, 10));
    QVERIFY(std::abs(m->view().azimuth_deg - az) > 10.0);
    const double orbit_ms = m->last_render_ms();
    qInfo("model view re-render %.1f ms", orbit_ms);
    QSignalSpy done(w_->extract_job(), &ExtractJob::done);
    w_->extract();
    QVERIFY(done.wait(180000));
    QVERIFY(w_->document().project().orbit);
    QCOMPARE(w_->document().project().orbit->azimuth_deg, m->view().azimuth_deg);
    QVERIFY(strokes().strokes.size() > 10);
  }

  void editsWithTheMouseAndUndoesBackToEveryState() {
    std::vector<StrokeSet> states{strokes()};
    QUndoStack* undo = w_->document().undo_stack();
    const int steps0 = undo->count();
    // Pick an unpicked stroke.
    use(Tool::Pick);
    const Stroke* unpicked = nullptr;
    std::optional<Eigen::Vector2f> at;
    for (const Stroke& s : strokes().strokes)
      if (!s.picked && s.shape.points.size() > 20 && (at = clear_point(strokes(), s, 8)))
        if ((unpicked = &s)) break;
    QVERIFY(unpicked);
    const std::uint64_t picked_id = unpicked->id;
    click(*at);
    QVERIFY(find(strokes(), picked_id)->picked);
    states.push_back(strokes());
    // Delete it.
    use(Tool::Delete);
    click(*at);
    QVERIFY(!find(strokes(), picked_id));
    states.push_back(strokes());
    // Merge two open strokes that meet at a corner.
    use(Tool::Merge);
    std::uint64_t a = 0, b = 0;
    std::optional<Eigen::Vector2f> pa, pb;
    for (const Stroke& s : strokes().strokes) {
      for (const Stroke& t : strokes().strokes) {
        if (s.id >= t.id || s.shape.closed || t.shape.closed) continue;
        if ((s.shape.points.back() - t.shape.points.front()).norm() > 2.0f) continue;
        if ((pa = clear_point(strokes(), s, 8)) && (pb = clear_point(strokes(), t, 8))) {
          a = s.id, b = t.id;
          break;
        }
      }
      if (a) break;
    }
    QVERIFY(a && b);
    const std::size_t before = strokes().strokes.size();
    click(*pa);
    click(*pb);
    QCOMPARE(strokes().strokes.size(), before - 1);
    QVERIFY(!find(strokes(), a) && !find(strokes(), b));
    states.push_back(strokes());
    // Insert a stroke by three clicks and Enter, where the paper is empty.
    use(Tool::Insert);
    const std::size_t n = strokes().strokes.size();
    const Eigen::Vector2f o = empty_box(w_->document().project());
    QVERIFY(o.x() > 0);
    for (const Eigen::Vector2f& p :
         {Eigen::Vector2f(o), Eigen::Vector2f(o + Eigen::Vector2f(50, 10)),
          Eigen::Vector2f(o + Eigen::Vector2f(100, 0))})
      click(p);
    QTest::keyClick(w_->canvas(), Qt::Key_Return);
    QCOMPARE(strokes().strokes.size(), n + 1);
    const Stroke& inserted = strokes().strokes.back();
    QCOMPARE(inserted.origin, StrokeOrigin::Drawn);
    QVERIFY(inserted.picked);
    QVERIFY((inserted.shape.points.front() - o).norm() < 2.0f);  // widget pixels are whole
    const std::uint64_t inserted_id = inserted.id;
    states.push_back(strokes());
    // Extend it at its end with one more point.
    use(Tool::Extend);
    click(o + Eigen::Vector2f(98, 1));
    click(o + Eigen::Vector2f(150, 30));
    QTest::keyClick(w_->canvas(), Qt::Key_Return);
    const Stroke* grown = nullptr;
    for (const Stroke& s : strokes().strokes)
      if (s.origin == StrokeOrigin::Drawn &&
          (s.shape.points.back() - (o + Eigen::Vector2f(150, 30))).norm() < 2.0f)
        grown = &s;
    QVERIFY(grown);
    (void)inserted_id;
    states.push_back(strokes());
    QCOMPARE(undo->count(), steps0 + 5);
    // Undo back through every state exactly, then redo forward.
    for (std::size_t k = states.size() - 1; k-- > 0;) {
      undo->undo();
      QVERIFY(strokes() == states[k]);
    }
    for (std::size_t k = 1; k < states.size(); ++k) {
      undo->redo();
      QVERIFY(strokes() == states[k]);
    }
  }

  void slidersAreOneUndoStepPerDragAndThePreviewFollows() {
    StylePanel* panel = w_->style_panel();
    QUndoStack* undo = w_->document().undo_stack();
    const StrokeSet before = strokes();
    const std::size_t polylines = w_->document().project().polylines.size();
    const int steps = undo->count();
    QSlider* mu = panel->mu_slider();
    emit mu->sliderPressed();
    for (int v : {200, 260, 320}) mu->setValue(v);
    emit mu->sliderReleased();
    QCOMPARE(undo->count(), steps + 1);                              // one drag, one step
    QVERIFY(w_->document().project().polylines.size() < polylines);  // fewer splits at larger μ
    QCOMPARE(w_->document().project().options.vectorize.mu, 320.0f);
    undo->undo();
    QVERIFY(strokes() == before);
    QCOMPARE(w_->document().project().polylines.size(), polylines);
    // The width: all picked strokes, one step, the preview re-rendered.
    const QImage image = w_->preview()->image();
    QSlider* t_max = panel->t_max_slider();
    emit t_max->sliderPressed();
    for (int v : {30, 35, 40}) t_max->setValue(v);
    emit t_max->sliderReleased();
    QCOMPARE(undo->count(), steps + 1);
    for (const Stroke& s : strokes().strokes)
      if (s.picked) QCOMPARE(s.thickness.t_max, 40.0f);
    QVERIFY(w_->preview()->image() != image);
    undo->undo();
    QVERIFY(strokes() == before);
    undo->redo();
  }

  void aMouseDragOnTheMuSliderIsOneStep() {
    QSlider* mu = w_->style_panel()->mu_slider();
    QUndoStack* undo = w_->document().undo_stack();
    const int steps = undo->index();
    const StrokeSet before = strokes();
    QStyleOptionSlider opt;
    opt.initFrom(mu);
    opt.orientation = mu->orientation();
    opt.minimum = mu->minimum();
    opt.maximum = mu->maximum();
    opt.sliderPosition = mu->sliderPosition();
    opt.sliderValue = mu->value();
    const QPoint handle =
        mu->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, mu).center();
    QTest::mousePress(mu, Qt::LeftButton, {}, handle);
    for (int dx = 10; dx <= 60; dx += 10) QTest::mouseMove(mu, handle + QPoint(dx, 0));
    QTest::mouseRelease(mu, Qt::LeftButton, {}, handle + QPoint(60, 0));
    QVERIFY(mu->value() > 160);
    QCOMPARE(w_->document().project().options.vectorize.mu, static_cast<float>(mu->value()));
    QCOMPARE(undo->index(), steps + 1);  // the whole drag: one step
    undo->undo();
    QVERIFY(strokes() == before);
  }

  void theStylePanelRestylesTheSelectionInOneStep() {
    use(Tool::Select);
    std::optional<Eigen::Vector2f> at;
    std::uint64_t id = 0;
    for (const Stroke& s : strokes().strokes)
      if (s.picked && (at = clear_point(strokes(), s, 8))) {
        id = s.id;
        break;
      }
    QVERIFY(at);
    click(*at);
    QCOMPARE(w_->canvas()->selection().size(), std::size_t{1});
    QUndoStack* undo = w_->document().undo_stack();
    const int steps = undo->index();
    const StrokeSet before = strokes();
    QComboBox* ink = w_->style_panel()->ink_combo();
    ink->setCurrentIndex(ink->findData(static_cast<int>(InkStyle::Kasure)));
    QCOMPARE(undo->index(), steps + 1);
    for (const Stroke& s : strokes().strokes)  // only the selected stroke changed
      QCOMPARE(s.style.ink == InkStyle::Kasure, s.id == id);
    undo->undo();
    QVERIFY(strokes() == before);
    w_->canvas()->clear_selection();
  }

  void opensAProjectDroppedOnTheWindow() {
    const QString file = dir_.filePath("dropped.suiboku");
    QVERIFY(w_->save_to(file));
    MainWindow other;
    QMimeData data;
    data.setUrls({QUrl::fromLocalFile(file)});
    QVERIFY(other.open_dropped(data));
    QCOMPARE(other.document().file(), std::filesystem::path(file.toStdString()));
    QVERIFY(other.document().strokes() == strokes());
  }

  void savesReopensExportsAndRecovers() {
    const QString file = dir_.filePath("bunny.suiboku");
    QVERIFY(w_->save_to(file));
    QVERIFY(!w_->document().modified());
    MainWindow other;
    QVERIFY(other.open_path(file, true));
    QVERIFY(other.document().strokes() == strokes());
    // Export.
    const QString png = dir_.filePath("painting.png"), svg = dir_.filePath("painting.svg");
    QVERIFY(w_->export_png(png));
    QVERIFY(w_->export_svg(svg));
    QImage exported(png);
    QVERIFY(!exported.isNull());
    QVERIFY(exported.width() > 500);
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QCOMPARE(static_cast<std::size_t>(text.count("<path")), strokes().num_picked());
    // An edit, autosaved, "crash", recovered.
    w_->canvas()->set_tool(Tool::Pick);
    use(Tool::Delete);
    std::optional<Eigen::Vector2f> at;
    for (const Stroke& s : strokes().strokes)
      if (s.picked && (at = clear_point(strokes(), s, 8))) break;
    QVERIFY(at);
    click(*at);
    QVERIFY(w_->document().modified());
    w_->autosave_now();
    const QString left = MainWindow::pending_recovery();
    QCOMPARE(left, file + ".autosave");
    MainWindow after_crash;
    QVERIFY(after_crash.recover(left));
    QVERIFY(after_crash.document().strokes() == strokes());
  }

  void drawsOnTheSimulatedDobotThroughTheRobotPanel() {
    RobotPanel* r = w_->robot_panel();
    r->set_sim_time_scale(40);
    QCOMPARE(r->ports()->currentData().toString(), QString("sim"));
    QVERIFY(r->plan());
    QVERIFY(r->summary()->text().contains("dips"));
    QSignalSpy ended(r, &RobotPanel::drawing_ended);
    // Draw, pause at a stroke end once the arm is under way, then resume from the journal.
    r->draw();
    QVERIFY(r->drawing());
    bool saw_arm = false;
    for (int waited = 0; ended.count() == 0 && waited < 120000; waited += 20) {
      QTest::qWait(20);
      if (w_->preview()->arm()) {
        saw_arm = true;
        r->pause();
      }
    }
    QCOMPARE(ended.count(), 1);
    QVERIFY2(ended[0][0].toString().startsWith("paused"), qPrintable(ended[0][0].toString()));
    QVERIFY(saw_arm);                          // the arm's position was drawn over the preview
    QVERIFY(r->resume_button()->isEnabled());  // the journal holds an unfinished drawing
    r->draw(true);
    QVERIFY(ended.wait(120000));
    QVERIFY2(ended[1][0].toString().startsWith("finished"), qPrintable(ended[1][0].toString()));
    QVERIFY(!r->resume_button()->isEnabled());
    // The simulated arm's paper, shown in the panel, has ink on it.
    const QImage paper = r->sim_paper().convertToFormat(QImage::Format_Grayscale8);
    QVERIFY(!paper.isNull());
    int ink = 0;
    for (int y = 0; y < paper.height(); ++y)
      for (int x = 0; x < paper.width(); ++x) ink += qGray(paper.pixel(x, y)) < 150;
    QVERIFY(ink > 1000);
  }

  void cleanupTestCase() {
    w_->document().undo_stack()->setClean();
    w_.reset();
  }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
