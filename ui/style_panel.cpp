#include "ui/style_panel.hpp"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "core/strokes/stroke_selection.hpp"
#include "ui/failure_report.hpp"
#include "ui/option_slider.hpp"

namespace suiboku::ui {
namespace {

// A slider's value beside it, wide enough for `widest` so the slider does not move as it changes.
QLabel* value_label(const char* widest) {
  auto* label = new QLabel;
  label->setMinimumWidth(label->fontMetrics().horizontalAdvance(widest));
  label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return label;
}

}  // namespace

StylePanel::StylePanel(Document& doc, std::function<std::set<std::uint64_t>()> selection,
                       QWidget* parent)
    : QWidget(parent), doc_(doc), selection_(std::move(selection)) {
  build_widgets();
  lay_out();
  connect_widgets();
  connect(&doc_, &Document::strokes_changed, this, &StylePanel::refresh);
  connect(&doc_, &Document::layers_changed, this, &StylePanel::refresh);
  refresh();
}

// The sliders are built from core's option declarations (ui/option_slider.hpp).
void StylePanel::build_widgets() {
  detail_ = option_slider(kDetailOption);
  detail_->setToolTip(tr("Which inner lines the painting draws: 0 the outline only, 1 rich"));
  mu_ = option_slider(kMuOption);
  t_max_ = option_slider(kTMaxOption);
  t_min_ = option_slider(kTMinOption);
  ink_ = new QComboBox;
  ink_->setObjectName("ink");
  // Readable names; the project file keeps core's ids (ink_style_name).
  const std::pair<InkStyle, QString> inks[] = {
      {InkStyle::NoutanGradient, tr("Noutan, light to dark")},
      {InkStyle::NoutanThick, tr("Noutan, dark ink")},
      {InkStyle::NoutanLight, tr("Noutan, light ink")},
      {InkStyle::Kasure, tr("Kasure (dry brush)")}};
  for (const auto& [style, name] : inks) {
    ink_->addItem(name, static_cast<int>(style));
    ink_->setItemData(ink_->count() - 1,
                      QString::fromUtf8(ink_style_name(style).data(),
                                        static_cast<qsizetype>(ink_style_name(style).size())),
                      Qt::ToolTipRole);
  }
  lambda_ = option_slider(kDippedRatioOption);
  t_dip_ = option_slider(kDipTimeOption);
  mu_value_ = value_label("0000.0");
  mu_value_->setObjectName("mu_value");
  detail_value_ = value_label("0.00");
  detail_value_->setObjectName("detail_value");
  mu_label_ = new QLabel;
  t_label_ = new QLabel;
  style_label_ = new QLabel;
}

void StylePanel::lay_out() {
  auto* form = new QFormLayout(this);
  auto* mu_row = new QHBoxLayout;
  mu_row->addWidget(mu_, 1);
  mu_row->addWidget(mu_value_);
  auto* detail_row = new QHBoxLayout;
  detail_row->addWidget(detail_, 1);
  detail_row->addWidget(detail_value_);
  form->addRow(option_label(kDetailOption), detail_row);
  form->addRow(option_label(kMuOption), mu_row);
  form->addRow("", mu_label_);
  form->addRow(option_label(kTMaxOption), t_max_);
  form->addRow(option_label(kTMinOption), t_min_);
  form->addRow("", t_label_);
  form->addRow(tr("Ink"), ink_);
  form->addRow(option_label(kDippedRatioOption), lambda_);
  form->addRow(option_label(kDipTimeOption), t_dip_);
  form->addRow("", style_label_);
}

// A slider's drag is one undo step (Document::begin_drag); each value is applied as it changes.
void StylePanel::connect_widgets() {
  for (QSlider* s : {detail_, mu_, t_max_, t_min_, lambda_, t_dip_})
    connect(s, &QSlider::sliderPressed, this, [this] { drag_ = doc_.begin_drag(); });
  for (QSlider* s : {detail_, mu_, t_max_, t_min_, lambda_, t_dip_})
    connect(s, &QSlider::sliderReleased, this, [this] { drag_ = 0; });
  connect(detail_, &QSlider::valueChanged, this, [this](int v) {
    detail_value_->setText(
        QString::number(static_cast<double>(kDetailOption.range.value(v)), 'f', 2));
    if (refreshing_) return;
    guarded(this, tr("Detail"), [&] { doc_.set_detail(kDetailOption.range.value(v), drag_); });
  });
  connect(mu_, &QSlider::valueChanged, this, [this](int v) {
    mu_value_->setText(QString::number(static_cast<double>(kMuOption.range.value(v)), 'g', 4));
    if (refreshing_) return;
    doc_.set_mu(kMuOption.range.value(v), drag_);
  });
  connect(t_max_, &QSlider::valueChanged, this, [this] { apply_thickness(); });
  connect(t_min_, &QSlider::valueChanged, this, [this] { apply_thickness(); });
  connect(lambda_, &QSlider::valueChanged, this, [this] { apply_style(); });
  connect(t_dip_, &QSlider::valueChanged, this, [this] { apply_style(); });
  connect(ink_, &QComboBox::currentIndexChanged, this, [this] { apply_style(); });
}

std::vector<std::uint64_t> StylePanel::targets() const {
  const std::set<std::uint64_t> sel = selection_ ? selection_() : std::set<std::uint64_t>{};
  std::vector<std::uint64_t> ids;
  for (const Stroke& s : doc_.strokes().strokes)
    if (sel.empty() ? s.picked : sel.count(s.id) > 0) ids.push_back(s.id);
  return ids;
}

void StylePanel::apply_thickness() {
  if (refreshing_) return;
  const auto ids = targets();
  if (ids.empty()) return;
  const float t_max = option_value(*t_max_, kTMaxOption);
  const Thickness t{std::min(option_value(*t_min_, kTMinOption), t_max), t_max};
  guarded(this, tr("Width"), [&] {
    StrokeEdit e = edit_set_thickness(doc_.strokes(), ids, t);
    e.kind = EditKind::Width;
    doc_.push_edit(std::move(e), drag_);
  });
}

void StylePanel::apply_style() {
  if (refreshing_) return;
  const auto ids = targets();
  if (ids.empty()) return;
  StrokeStyle st;
  st.ink = static_cast<InkStyle>(ink_->currentData().toInt());
  st.dipped_ratio = option_value(*lambda_, kDippedRatioOption);
  st.dip_time_s = option_value(*t_dip_, kDipTimeOption);
  guarded(this, tr("Style"), [&] {
    StrokeEdit e = edit_set_style(doc_.strokes(), ids, st);
    e.kind = EditKind::Style;
    doc_.push_edit(std::move(e), drag_);
  });
}

void StylePanel::refresh() {
  refreshing_ = true;
  detail_->setEnabled(!doc_.strokes().strokes.empty());
  if (!detail_->isSliderDown())
    set_option_value(*detail_, kDetailOption, doc_.project().options.selection.detail);
  detail_value_->setText(
      QString::number(static_cast<double>(option_value(*detail_, kDetailOption)), 'f', 2));
  mu_->setEnabled(doc_.can_split());
  set_option_value(*mu_, kMuOption, doc_.project().options.vectorize.mu);
  mu_value_->setText(QString::number(static_cast<double>(option_value(*mu_, kMuOption)), 'g', 4));
  mu_label_->setText(doc_.can_split() ? tr("%1 polylines").arg(doc_.project().polylines.size())
                                      : tr("extract to split again"));
  const auto ids = targets();
  if (!ids.empty()) {
    const Stroke* s = nullptr;
    for (const Stroke& k : doc_.strokes().strokes)
      if (k.id == ids.front()) s = &k;
    if (!t_max_->isSliderDown() && !t_min_->isSliderDown()) {
      set_option_value(*t_max_, kTMaxOption, s->thickness.t_max);
      set_option_value(*t_min_, kTMinOption, s->thickness.t_min);
    }
    if (!lambda_->isSliderDown() && !t_dip_->isSliderDown()) {
      ink_->setCurrentIndex(ink_->findData(static_cast<int>(s->style.ink)));
      set_option_value(*lambda_, kDippedRatioOption, s->style.dipped_ratio);
      set_option_value(*t_dip_, kDipTimeOption, s->style.dip_time_s);
    }
  }
  const float t_max = option_value(*t_max_, kTMaxOption);
  t_label_->setText(
      tr("t_max %1 px, t_min %2 px on %3 strokes")
          .arg(static_cast<double>(t_max))
          .arg(static_cast<double>(std::min(option_value(*t_min_, kTMinOption), t_max)))
          .arg(ids.size()));
  style_label_->setText(tr("λ %1/%2, T_dip %3 s")
                            .arg(lambda_->value())
                            .arg(static_cast<double>(kDippedRatioOption.range.steps_per_unit))
                            .arg(static_cast<double>(option_value(*t_dip_, kDipTimeOption))));
  refreshing_ = false;
}

}  // namespace suiboku::ui
