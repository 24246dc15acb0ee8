// The stroke canvas (ui/stroke_canvas.hpp) with synthesized mouse events: pick, delete, merge,
// insert and extend, each one undo step, undone and redone back to the exact states.
#include <QComboBox>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "tests/ui/window_fixture.hpp"

using namespace suiboku;
using namespace suiboku::ui;
using namespace suiboku::ui::testing;

class StrokeCanvasTest : public BunnyWindowTest {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(open_bunny()); }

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

  // Issue 18: the stroke under the cursor is highlighted and told in the status bar, and where a
  // speck lies on a long picked stroke the click takes the long one.
  void hoverHighlightsAndAClickPrefersTheLongStrokeOverASpeck() {
    use(Tool::Pick);
    const Stroke* longest = nullptr;
    for (const Stroke& s : strokes().strokes)
      if (s.picked && clear_point(strokes(), s, 12) &&
          (!longest || polyline_length(s.shape) > polyline_length(longest->shape)))
        longest = &s;
    QVERIFY(longest);
    const std::uint64_t long_id = longest->id;
    const Eigen::Vector2f at = *clear_point(strokes(), *longest, 12);
    // A 4 px speck right on it (inserted as the artist would, unpicked).
    StrokeEdit add = edit_insert(strokes(), Polyline2D{{at, at + Eigen::Vector2f(4, 0)}, false},
                                 w_->document().project().options.thickness,
                                 w_->document().project().options.style);
    w_->document().push_edit(std::move(add));
    const std::uint64_t speck = strokes().next_id - 1;
    QVERIFY(find(strokes(), speck));
    w_->document().push_edit(edit_set_picked(strokes(), {speck}, false));
    const QPoint px = w_->canvas()->to_widget(at).toPoint();
    QTest::mouseMove(w_->canvas(), px + QPoint(40, 40));
    QTest::mouseMove(w_->canvas(), px);
    QCOMPARE(w_->canvas()->hovered(), std::optional<std::uint64_t>(long_id));
    QVERIFY2(w_->statusBar()->currentMessage().contains(QString("Stroke %1:").arg(long_id)) &&
                 w_->statusBar()->currentMessage().contains(" px"),
             qPrintable(w_->statusBar()->currentMessage()));
    // The highlight is drawn: the canvas under the cursor differs from an unhovered render.
    const QImage hovered = w_->canvas()->grab().toImage();
    QTest::mouseMove(w_->canvas(), QPoint(2, 2));
    QVERIFY(w_->canvas()->hovered() != std::optional<std::uint64_t>(long_id));
    QVERIFY(w_->canvas()->grab().toImage() != hovered);
    click(at);  // Pick toggles the long stroke, not the speck
    QVERIFY(!find(strokes(), long_id)->picked);
    QVERIFY(!find(strokes(), speck)->picked);
    for (int i = 0; i < 3; ++i) w_->document().undo_stack()->undo();
    QVERIFY(!find(strokes(), speck));
    QVERIFY(find(strokes(), long_id)->picked);
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(StrokeCanvasTest)
#include "test_stroke_canvas.moc"
