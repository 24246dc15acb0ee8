// The stroke panel: the automatic selection's detail (0 outline only … 1 rich; picks anew,
// core/pipeline/reselect.hpp), the splitting ratio μ, the maximum and minimum widths t_max and
// t_min (Eq. 3), and the style of the selected strokes — Noutan gradient / thick / light or Kasure,
// λ = L_dip / L_brush and T_dip. Every slider's range, default, scaling and label is core's
// option declaration (kDetailOption, kMuOption, kTMaxOption, kTMinOption, kDippedRatioOption,
// kDipTimeOption; ui/option_slider.hpp). Widths and
// style act on the selection, or on every picked stroke when nothing is selected. Each slider drag
// is one undo step; the preview follows while it moves.
#pragma once

#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QWidget>
#include <functional>
#include <set>

#include "ui/document.hpp"

namespace suiboku::ui {

class StylePanel : public QWidget {
  Q_OBJECT

 public:
  StylePanel(Document& doc, std::function<std::set<std::uint64_t>()> selection,
             QWidget* parent = nullptr);
  QSlider* detail_slider() { return detail_; }
  QSlider* mu_slider() { return mu_; }
  QSlider* t_max_slider() { return t_max_; }
  QSlider* t_min_slider() { return t_min_; }
  QSlider* dipped_ratio_slider() { return lambda_; }
  QSlider* dip_time_slider() { return t_dip_; }
  QComboBox* ink_combo() { return ink_; }
  // Shows the values of the strokes the panel acts on.
  void refresh();

 private:
  void build_widgets();
  void lay_out();
  void connect_widgets();
  std::vector<std::uint64_t> targets() const;
  void apply_thickness();
  void apply_style();
  Document& doc_;
  std::function<std::set<std::uint64_t>()> selection_;
  QSlider *detail_, *mu_, *t_max_, *t_min_, *lambda_, *t_dip_;
  QLabel *detail_value_, *mu_value_, *mu_label_, *t_label_, *style_label_;
  QComboBox* ink_;
  int drag_ = 0;
  bool refreshing_ = false;
};

}  // namespace suiboku::ui
