// The stroke panel (ui/style_panel.hpp): a slider drag is one undo step (μ re-splits, the width
// re-renders the preview), a real mouse drag on the μ slider too, the ink style restyles the
// selection in one step; the detail slider picks anew in one step per drag.
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "core/pipeline/option_registry.hpp"
#include "core/pipeline/project.hpp"
#include "core/strokes/stroke_selection.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/option_slider.hpp"

using namespace suiboku;
using namespace suiboku::ui;
using namespace suiboku::ui::testing;

class StylePanelTest : public BunnyWindowTest {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(open_bunny()); }

  void slidersAreOneUndoStepPerDragAndThePreviewFollows() {
    StylePanel* panel = w_->style_panel();
    QUndoStack* undo = w_->document().undo_stack();
    const StrokeSet before = strokes();
    const std::size_t polylines = w_->document().project().polylines.size();
    const auto polylines_before = w_->document().project().polylines;
    const int steps = undo->count();
    QSlider* mu = panel->mu_slider();
    emit mu->sliderPressed();
    for (int v : {200, 260, 320}) mu->setValue(v);
    emit mu->sliderReleased();
    QCOMPARE(undo->count(), steps + 1);  // one drag, one step
    // Re-split at the new μ (the painter's joining then decides the count, so compare content).
    QVERIFY(w_->document().project().polylines != polylines_before);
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

  void theDetailSliderPicksAnewInOneStepPerDragAndTheProjectKeepsIt() {
    StylePanel* panel = w_->style_panel();
    QUndoStack* undo = w_->document().undo_stack();
    const StrokeSet before = strokes();
    const float detail_before = w_->document().project().options.selection.detail;
    const int steps = undo->index();
    QSlider* detail = panel->detail_slider();
    QVERIFY(detail->isEnabled());
    // Detail 0, by a drag through 0.25: one step; exactly the outside strokes are picked.
    emit detail->sliderPressed();
    for (int v : {5, 0}) detail->setValue(v);
    emit detail->sliderReleased();
    QCOMPARE(undo->index(), steps + 1);
    QCOMPARE(w_->document().project().options.selection.detail, 0.0f);
    std::size_t outside = 0;
    for (const Stroke& s : strokes().strokes) {
      if (s.origin == StrokeOrigin::Drawn) continue;
      QCOMPARE(s.picked, s.region == Region::Outside);
      outside += s.region == Region::Outside;
    }
    QVERIFY(outside > 0);
    // Detail 1, a key press: a step of its own, every stroke picked at 0 still picked, more added.
    const StrokeSet at_zero = strokes();
    detail->setValue(20);
    QCOMPARE(undo->index(), steps + 2);
    for (std::size_t i = 0; i < at_zero.strokes.size(); ++i)
      if (at_zero.strokes[i].picked) QVERIFY(strokes().strokes[i].picked);
    QVERIFY(strokes().num_picked() > at_zero.num_picked());
    QCOMPARE(detail_value(), QString("1.00"));
    // Saved, the detail is the project's.
    const QString file = dir_.filePath("detail.suiboku");
    QVERIFY(w_->save_to(file));
    QCOMPARE(load_project(file.toStdString()).project.options.selection.detail, 1.0f);
    // Undo, twice: the picks and the detail as they were.
    undo->undo();
    undo->undo();
    QVERIFY(strokes() == before);
    QCOMPARE(w_->document().project().options.selection.detail, detail_before);
    QCOMPARE(detail->value(), kDetailOption.range.position(detail_before));
  }

  QString detail_value() { return w_->style_panel()->findChild<QLabel*>("detail_value")->text(); }

  // Every option of core's registry that the GUI edits (it has a label) has its slider, named by
  // its key, over exactly the declared range, labelled with the declared label.
  void theSlidersAreBuiltFromCoresOptionTables() {
    StylePanel* panel = w_->style_panel();
    auto* form = qobject_cast<QFormLayout*>(panel->layout());
    QVERIFY(form != nullptr);
    int edited = 0;
    for (const OptionSpec* o : core_options()) {
      if (o->label.empty()) continue;
      ++edited;
      const QString key = QString::fromUtf8(o->key.data(), static_cast<qsizetype>(o->key.size()));
      auto* slider = panel->findChild<QSlider*>(key);
      QVERIFY2(slider != nullptr, qPrintable(key));
      QCOMPARE(slider->minimum(), o->range.position(o->range.min));
      QCOMPARE(slider->maximum(), o->range.position(o->range.max));
      QWidget* label = nullptr;
      for (int row = 0; row < form->rowCount() && !label; ++row) {
        QLayoutItem* field = form->itemAt(row, QFormLayout::FieldRole);
        const bool here = field && (field->widget() == slider ||
                                    (field->layout() && field->layout()->indexOf(slider) >= 0));
        if (here) label = form->itemAt(row, QFormLayout::LabelRole)->widget();
      }
      auto* text = qobject_cast<QLabel*>(label);
      QVERIFY2(text != nullptr, qPrintable(key));
      QCOMPARE(text->text(), option_label(*o));
    }
    QCOMPARE(edited, 6);  // detail, μ, t_max, t_min, λ, T_dip
    QCOMPARE(panel->mu_slider()->objectName(), QString("mu"));
    // A fresh panel starts at the published defaults (μ in percent, λ in twelfths, T_dip in
    // tenths of a second).
    Document empty;
    StylePanel fresh(empty, {});
    QCOMPARE(fresh.detail_slider()->value(), 10);  // 0.5 in twentieths
    QVERIFY(!fresh.detail_slider()->isEnabled());  // nothing to pick yet
    QCOMPARE(fresh.mu_slider()->value(), 160);
    QCOMPARE(fresh.t_max_slider()->value(), 25);
    QCOMPARE(fresh.t_min_slider()->value(), 4);
    QCOMPARE(fresh.dipped_ratio_slider()->value(), 4);
    QCOMPARE(fresh.dip_time_slider()->value(), 15);
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(StylePanelTest)
#include "test_style_panel.moc"
