#include "core/pipeline/option_registry.hpp"

#include "core/ink/ink_model.hpp"
#include "core/ink/paper.hpp"
#include "core/lines/lines.hpp"
#include "core/pipeline/paint_pipeline.hpp"
#include "core/simplify/simplifier.hpp"
#include "core/strokes/stroke_selection.hpp"
#include "core/strokes/strokes.hpp"
#include "core/vectorize/corners.hpp"
#include "core/vectorize/polyline_joining.hpp"
#include "core/vectorize/skeleton_chains.hpp"
#include "core/vectorize/vectorize.hpp"
#include "core/view/silhouette.hpp"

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
                                                      &kPaperMarginOption,
                                                      &kScFadeOption,
                                                      &kArMinNdotVOption,
                                                      &kMaxCornerAngleOption,
                                                      &kMinCornerSpacingOption,
                                                      &kSpurLengthOption,
                                                      &kSilhouetteDistanceOption,
                                                      &kSilhouetteFractionOption,
                                                      &kMinFragmentOption,
                                                      &kInkC1Option,
                                                      &kInkC2Option,
                                                      &kInkC3Option,
                                                      &kLightToneOption,
                                                      &kThickToneOption,
                                                      &kSpendAreaOption,
                                                      &kBristlesOption,
                                                      &kDryOnsetOption};
  return options;
}

}  // namespace suiboku
