// The undo commands (ui/stroke_edit_command.hpp): a StrokeEditCommand applies and reverts its
// core edit exactly; a SplitCommand also sets μ and the polylines; the steps of one drag merge
// into one undo step, and nothing else merges.
#include <QTest>
#include <QUndoStack>

#include "core/strokes/stroke_edits.hpp"
#include "tests/support/strokes.hpp"
#include "ui/document.hpp"
#include "ui/stroke_edit_command.hpp"

using namespace suiboku;
using namespace suiboku::ui;

namespace {

StrokeEdit widen(const StrokeSet& set, std::uint64_t id, float t_max) {
  return edit_set_thickness(set, {id}, {4.0f, t_max});
}

// Two horizontal polylines, a re-vectorization's output, one outside and one inside.
std::vector<Polyline2D> two_lines(float y) {
  return {{{{100.0f, y}, {300.0f, y}}, false},
          {{{100.0f, y + 200.0f}, {300.0f, y + 200.0f}}, false}};
}
const std::vector<Region> kRegions{Region::Outside, Region::Inside};

}  // namespace

class StrokeEditCommandTest : public QObject {
  Q_OBJECT

  Document doc_;
  StrokeSet start_;

 private slots:
  void init() {
    doc_.set_extraction(test::wavy_painting(InkStyle::NoutanThick, 3));
    doc_.undo_stack()->clear();
    start_ = doc_.strokes();
  }

  // The history's untranslated text is the kind's own name, for every kind (the table the
  // translations come from follows the enum's order).
  void everyEditKindIsNamedInTheHistoryByItsName() {
    const auto names = enum_names(EditKind{});
    for (std::size_t k = 0; k < names.size(); ++k)
      QCOMPARE(edit_text(static_cast<EditKind>(k)),
               QString::fromUtf8(names[k].data(), static_cast<int>(names[k].size())));
  }

  // Steps of one drag merge only while they are the same kind of edit: the delete removes what
  // the unpick inserted, so only the kinds tell them apart.
  void stepsOfDifferentKindsDoNotMerge() {
    QUndoStack& undo = *doc_.undo_stack();
    undo.push(new StrokeEditCommand(doc_, edit_set_picked(doc_.strokes(), {1}, false), 7));
    undo.push(new StrokeEditCommand(doc_, edit_delete(doc_.strokes(), {1}), 7));
    QCOMPARE(undo.count(), 2);
    QCOMPARE(undo.text(0), QString("Unpick"));
    QCOMPARE(undo.text(1), QString("Delete"));
  }

  void anEditIsAppliedAndRevertedExactly() {
    StrokeEditCommand delete_two(doc_, edit_delete(doc_.strokes(), {2}), 0);
    QCOMPARE(delete_two.text(), QString("Delete"));
    QCOMPARE(delete_two.id(), -1);  // no drag: never merged
    delete_two.redo();
    QCOMPARE(doc_.strokes().strokes.size(), std::size_t{2});
    QVERIFY(!doc_.strokes().find(2));
    QVERIFY(*doc_.strokes().find(1) == start_.strokes[0]);
    QVERIFY(*doc_.strokes().find(3) == start_.strokes[2]);
    delete_two.undo();
    QVERIFY(doc_.strokes() == start_);
    delete_two.redo();  // and again: redo after undo is the same edit
    QCOMPARE(doc_.strokes().strokes.size(), std::size_t{2});
  }

  void theStepsOfOneDragAreOneUndoStep() {
    QUndoStack& undo = *doc_.undo_stack();
    for (const float t_max : {30.0f, 35.0f, 40.0f})
      undo.push(new StrokeEditCommand(doc_, widen(doc_.strokes(), 1, t_max), 7));
    QCOMPARE(undo.count(), 1);
    QCOMPARE(doc_.strokes().find(1)->thickness.t_max, 40.0f);
    undo.undo();
    QVERIFY(doc_.strokes() == start_);  // back past all three steps
    undo.redo();
    QCOMPARE(doc_.strokes().find(1)->thickness.t_max, 40.0f);
  }

  void otherDragsOtherEditsAndUnchainedEditsStaySeparate() {
    QUndoStack& undo = *doc_.undo_stack();
    undo.push(new StrokeEditCommand(doc_, widen(doc_.strokes(), 1, 30.0f), 0));
    undo.push(new StrokeEditCommand(doc_, widen(doc_.strokes(), 1, 35.0f), 0));  // no drag
    QCOMPARE(undo.count(), 2);
    undo.push(new StrokeEditCommand(doc_, widen(doc_.strokes(), 1, 40.0f), 1));
    undo.push(new StrokeEditCommand(doc_, widen(doc_.strokes(), 1, 45.0f), 2));  // another drag
    QCOMPARE(undo.count(), 4);
    StrokeStyle kasure;
    kasure.ink = InkStyle::Kasure;
    undo.push(new StrokeEditCommand(doc_, edit_set_style(doc_.strokes(), {1}, kasure), 2));
    QCOMPARE(undo.count(), 5);  // the same drag, another kind of edit
    undo.push(new StrokeEditCommand(doc_, widen(doc_.strokes(), 2, 30.0f), 3));
    undo.push(new StrokeEditCommand(doc_, widen(doc_.strokes(), 3, 30.0f), 3));
    QCOMPARE(undo.count(), 7);  // one drag, but the second step does not undo the first's
    while (undo.canUndo()) undo.undo();
    QVERIFY(doc_.strokes() == start_);
  }

  void aSplitSetsMuThePolylinesAndTheStrokes() {
    const std::vector<Polyline2D> before = doc_.project().polylines, after = two_lines(50);
    const StrokeEdit edit = edit_split(doc_.strokes(), after, kRegions);
    StrokeSet expected = start_;
    apply(expected, edit);
    doc_.undo_stack()->push(new SplitCommand(doc_, 160.0f, before, 80.0f, after, edit, 0));
    QCOMPARE(doc_.undo_stack()->text(0), QString("Split (μ 80)"));
    QCOMPARE(doc_.project().options.vectorize.mu, 80.0f);
    QVERIFY(doc_.project().polylines == after);
    QVERIFY(doc_.strokes() == expected);
    QCOMPARE(doc_.strokes().strokes.size(), std::size_t{2});  // the vectorized strokes replaced
    doc_.undo_stack()->undo();
    QCOMPARE(doc_.project().options.vectorize.mu, 160.0f);
    QVERIFY(doc_.project().polylines == before);
    QVERIFY(doc_.strokes() == start_);
  }

  void aDraggedSplitIsOneStepFromTheFirstMuToTheLast() {
    QUndoStack& undo = *doc_.undo_stack();
    const std::vector<Polyline2D> original = doc_.project().polylines;
    float mu = 160.0f;
    for (const float next : {120.0f, 100.0f, 80.0f}) {
      const auto lines = two_lines(next);
      undo.push(new SplitCommand(doc_, mu, doc_.project().polylines, next, lines,
                                 edit_split(doc_.strokes(), lines, kRegions), 4));
      mu = next;
    }
    QCOMPARE(undo.count(), 1);
    QCOMPARE(undo.text(0), QString("Split (μ 80)"));
    QVERIFY(doc_.project().polylines == two_lines(80.0f));
    undo.undo();
    QCOMPARE(doc_.project().options.vectorize.mu, 160.0f);
    QVERIFY(doc_.project().polylines == original);
    QVERIFY(doc_.strokes() == start_);
    undo.redo();
    QCOMPARE(doc_.project().options.vectorize.mu, 80.0f);
    QVERIFY(doc_.project().polylines == two_lines(80.0f));
  }
};

QTEST_MAIN(StrokeEditCommandTest)
#include "test_stroke_edit_command.moc"
