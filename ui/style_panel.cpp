#include "ui/style_panel.hpp"

#include <QFormLayout>
#include <QVBoxLayout>

#include "core/base/error.hpp"

namespace suiboku::ui {

StylePanel::StylePanel(Document& doc, std::function<std::set<std::uint64_t>()> selection,
                       QWidget* parent)
    : QWidget(parent), doc_(doc), selection_(std::move(selection)) {
  auto* form = new QFormLayout(this);
  mu_ = slider(20, 600, 160);
  mu_->setObjectName("mu");
  t_max_ = slider(2, 80, 25);
  t_max_->setObjectName("t_max");
  t_min_ = slider(1, 80, 4);
  t_min_->setObjectName("t_min");
  ink_ = new QComboBox;
  ink_->setObjectName("ink");
  for (const InkStyle s :
       {InkStyle::NoutanGradient, InkStyle::NoutanThick, InkStyle::NoutanLight, InkStyle::Kasure})
    ink_->addItem(QString::fromUtf8(std::string(ink_style_name(s)).c_str()), static_cast<int>(s));
  lambda_ = slider(1, 7, 4);
  lambda_->setObjectName("lambda");
  t_dip_ = slider(5, 30, 15);
  t_dip_->setObjectName("t_dip");
  mu_label_ = new QLabel;
  t_label_ = new QLabel;
  style_label_ = new QLabel;
  form->addRow("Splitting ratio μ", mu_);
  form->addRow("", mu_label_);
  form->addRow("Max width t_max", t_max_);
  form->addRow("Min width t_min", t_min_);
  form->addRow("", t_label_);
  form->addRow("Ink", ink_);
  form->addRow("Dipped ratio λ", lambda_);
  form->addRow("Dip time T_dip", t_dip_);
  form->addRow("", style_label_);

  for (QSlider* s : {mu_, t_max_, t_min_, lambda_, t_dip_})
    connect(s, &QSlider::sliderPressed, this, [this] { drag_ = doc_.begin_drag(); });
  for (QSlider* s : {mu_, t_max_, t_min_, lambda_, t_dip_})
    connect(s, &QSlider::sliderReleased, this, [this] { drag_ = 0; });
  connect(mu_, &QSlider::valueChanged, this, [this](int v) {
    if (refreshing_) return;
    doc_.set_mu(static_cast<float>(v), drag_);
  });
  connect(t_max_, &QSlider::valueChanged, this, [this] { apply_thickness(); });
  connect(t_min_, &QSlider::valueChanged, this, [this] { apply_thickness(); });
  connect(lambda_, &QSlider::valueChanged, this, [this] { apply_style(); });
  connect(t_dip_, &QSlider::valueChanged, this, [this] { apply_style(); });
  connect(ink_, &QComboBox::currentIndexChanged, this, [this] { apply_style(); });
  connect(&doc_, &Document::strokes_changed, this, &StylePanel::refresh);
  connect(&doc_, &Document::layers_changed, this, &StylePanel::refresh);
  refresh();
}

QSlider* StylePanel::slider(int lo, int hi, int value) {
  auto* s = new QSlider(Qt::Horizontal);
  s->setRange(lo, hi);
  s->setValue(value);
  return s;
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
  Thickness t{static_cast<float>(std::min(t_min_->value(), t_max_->value())),
              static_cast<float>(t_max_->value())};
  try {
    StrokeEdit e = edit_set_thickness(doc_.strokes(), ids, t);
    e.name = "Width";
    doc_.push_edit(std::move(e), drag_);
  } catch (const Error&) {
  }
}

void StylePanel::apply_style() {
  if (refreshing_) return;
  const auto ids = targets();
  if (ids.empty()) return;
  StrokeStyle st;
  st.ink = static_cast<InkStyle>(ink_->currentData().toInt());
  st.dipped_ratio = static_cast<float>(lambda_->value()) / 12.0f;
  st.dip_time_s = static_cast<float>(t_dip_->value()) / 10.0f;
  StrokeEdit e = edit_set_style(doc_.strokes(), ids, st);
  e.name = "Style";
  doc_.push_edit(std::move(e), drag_);
}

void StylePanel::refresh() {
  refreshing_ = true;
  mu_->setEnabled(doc_.can_split());
  mu_->setValue(static_cast<int>(std::lround(doc_.project().options.vectorize.mu)));
  mu_label_->setText(doc_.can_split() ? QString("%1 polylines").arg(doc_.project().polylines.size())
                                      : "extract to split again");
  const auto ids = targets();
  if (!ids.empty()) {
    const Stroke* s = nullptr;
    for (const Stroke& k : doc_.strokes().strokes)
      if (k.id == ids.front()) s = &k;
    if (!t_max_->isSliderDown() && !t_min_->isSliderDown()) {
      t_max_->setValue(static_cast<int>(std::lround(s->thickness.t_max)));
      t_min_->setValue(static_cast<int>(std::lround(s->thickness.t_min)));
    }
    if (!lambda_->isSliderDown() && !t_dip_->isSliderDown()) {
      ink_->setCurrentIndex(ink_->findData(static_cast<int>(s->style.ink)));
      lambda_->setValue(static_cast<int>(std::lround(s->style.dipped_ratio * 12.0f)));
      t_dip_->setValue(static_cast<int>(std::lround(s->style.dip_time_s * 10.0f)));
    }
  }
  t_label_->setText(QString("t_max %1 px, t_min %2 px on %3 strokes")
                        .arg(t_max_->value())
                        .arg(std::min(t_min_->value(), t_max_->value()))
                        .arg(ids.size()));
  style_label_->setText(
      QString("λ %1/12, T_dip %2 s").arg(lambda_->value()).arg(t_dip_->value() / 10.0));
  refreshing_ = false;
}

}  // namespace suiboku::ui
