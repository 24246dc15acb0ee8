// Sliders from core's option declarations (ui/option_slider.hpp): range, default and scaling are
// the option's, and so is the translated label.
#include <QTest>

#include "core/strokes/strokes.hpp"
#include "ui/option_slider.hpp"

using namespace suiboku;
using namespace suiboku::ui;

class OptionSliderTest : public QObject {
  Q_OBJECT

 private slots:
  void positionsAreWholeStepsOfTheOption() {
    std::unique_ptr<QSlider> lambda(option_slider(kDippedRatioOption));
    QCOMPARE(lambda->minimum(), 1);  // twelfths: 1/12 … 7/12
    QCOMPARE(lambda->maximum(), 7);
    QCOMPARE(lambda->value(), 4);  // 4/12, the paper's default
    QCOMPARE(option_value(*lambda, kDippedRatioOption), 4.0f / 12.0f);
    set_option_value(*lambda, kDippedRatioOption, 6.0f / 12.0f);
    QCOMPARE(lambda->value(), 6);
    std::unique_ptr<QSlider> t_dip(option_slider(kDipTimeOption));
    QCOMPARE(t_dip->minimum(), 5);  // tenths of a second: 0.5 … 3 s
    QCOMPARE(t_dip->maximum(), 30);
    t_dip->setValue(22);
    QCOMPARE(option_value(*t_dip, kDipTimeOption), 2.2f);
    set_option_value(*t_dip, kDipTimeOption, 10.0f);  // beyond the range: the slider clamps
    QCOMPARE(t_dip->value(), 30);
  }
};

QTEST_MAIN(OptionSliderTest)
#include "test_option_slider.moc"
