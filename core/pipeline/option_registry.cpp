#include "core/pipeline/option_registry.hpp"

#include "core/ink/paper.hpp"
#include "core/lines/lines.hpp"
#include "core/pipeline/paint_pipeline.hpp"
#include "core/simplify/simplifier.hpp"
#include "core/strokes/stroke_selection.hpp"
#include "core/strokes/strokes.hpp"
#include "core/vectorize/polyline_joining.hpp"
#include "core/vectorize/vectorize.hpp"

namespace suiboku {

const std::vector<const OptionSpec*>& core_options() {
  static const std::vector<const OptionSpec*> options{&kLineTypesOption,
                                                      &kScThresholdOption,
                                                      &kArThresholdOption,
                                                      &kCreaseAngleOption,
                                                      &kSimplifierOption,
                                                      &kSimplifierThresholdOption,
                                                      &kMuOption,
                                                      &kMinLengthOption,
                                                      &kPickOption,
                                                      &kDetailOption,
                                                      &JoinOptions::kGapOption,
                                                      &JoinOptions::kOutlineTurnOption,
                                                      &JoinOptions::kInnerTurnOption,
                                                      &kTMinOption,
                                                      &kTMaxOption,
                                                      &kDippedRatioOption,
                                                      &kDipTimeOption,
                                                      &kPaperWidthOption,
                                                      &kPaperHeightOption,
                                                      &kPaperMarginOption};
  return options;
}

}  // namespace suiboku
