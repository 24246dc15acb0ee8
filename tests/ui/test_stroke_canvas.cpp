// The stroke canvas (ui/stroke_canvas.hpp) with synthesized mouse events: pick, delete, merge,
// insert and extend, each one undo step, undone and redone back to the exact states.
#include <QApplication>
#include <QComboBox>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "tests/ui/window_fixture.hpp"

using namespace suiboku;
using namespace suiboku::ui;
using namespace suiboku::ui::testing;

namespace {

// Whether an ink pixel (darker than mid-grey) lies within 2 px of `p`, by looking.
bool near_ink(const cv::Mat& ink, const Eigen::Vector2f& p) {
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      const int x = static_cast<int>(std::floor(p.x())) + dx;
      const int y = static_cast<int>(std::floor(p.y())) + dy;
      if (x < 0 || y < 0 || x >= ink.cols || y >= ink.rows || ink.at<std::uint8_t>(y, x) >= 128)
        continue;
      if ((p - Eigen::Vector2f(static_cast<float>(x), static_cast<float>(y))).norm() <= 2.0f)
        return true;
    }
  return false;
}

float distance_to_chord(const Eigen::Vector2f& p, const Eigen::Vector2f& a,
                        const Eigen::Vector2f& b) {
  const Eigen::Vector2f d = (b - a).normalized();
  const Eigen::Vector2f r = p - a;
  return std::abs(r.x() * d.y() - r.y() * d.x());
}

// On a stroke that lies on the ink: a stretch of about 30 px that bends at least 3 px off its
// chord, a chord that leaves the ink, and the points before and after it (each piece at least
// 25 px long); (i, j) or nothing.
std::optional<std::pair<std::size_t, std::size_t>> curved_gap(const Stroke& s, const cv::Mat& ink) {
  const auto& p = s.shape.points;
  if (s.shape.closed || polyline_length(s.shape) < 100.0f) return std::nullopt;
  for (const auto& q : p)
    if (!near_ink(ink, q)) return std::nullopt;
  std::vector<float> at{0.0f};
  for (std::size_t k = 1; k < p.size(); ++k) at.push_back(at.back() + (p[k] - p[k - 1]).norm());
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (at[i] < 25.0f) continue;
    std::size_t j = i;
    while (j + 1 < p.size() && at[j] - at[i] < 30.0f) ++j;
    if (at.back() - at[j] < 25.0f) break;
    float bend = 0.0f;
    for (std::size_t k = i; k <= j; ++k) bend = std::max(bend, distance_to_chord(p[k], p[i], p[j]));
    // ... and the straight chord leaves the ink (where the ink is wide, a straight bridge stays
    // on it and would be right).
    bool chord_leaves_ink = false;
    for (float t = 0.1f; t < 0.95f; t += 0.1f)
      chord_leaves_ink |= !near_ink(ink, p[i] + t * (p[j] - p[i]));
    if (bend >= 3.0f && chord_leaves_ink) return std::make_pair(i, j);
  }
  return std::nullopt;
}

// Answers the next prompt for a straight bridge: Straight bridge (`accept`) or Cancel.
void answer_bridge_prompt(bool& asked, bool accept) {
  QTimer::singleShot(100, [&asked, accept] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    asked = box && box->objectName() == "straight_bridge";
    if (!box) return;
    if (accept)
      box->findChild<QPushButton*>("straight_bridge_button")->click();
    else
      box->button(QMessageBox::Cancel)->click();
  });
}

}  // namespace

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
      if (!s.picked && s.shape.points.size() > 20 &&
          (at = clear_point(strokes(), s, click_clearance())))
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
        if ((pa = clear_point(strokes(), s, click_clearance())) &&
            (pb = clear_point(strokes(), t, click_clearance()))) {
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

  // The stroke under the cursor is highlighted and told in the status bar, and where a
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

  // A merge over a curved gap of the outline bridges along the drawing's ink (every
  // point within 2 px of ink, off the straight chord); Undo gives back both strokes exactly.
  void mergeBridgesAlongTheInkOfACurvedGap() {
    const cv::Mat& ink = w_->document().layers().simplified;
    QVERIFY(!ink.empty());
    const Stroke* curved = nullptr;
    std::optional<std::pair<std::size_t, std::size_t>> gap;
    for (const Stroke& s : strokes().strokes)
      if ((gap = curved_gap(s, ink)) && (curved = &s)) break;
    QVERIFY(curved);
    // Cut the stretch out: two drawn strokes on either side of a curved gap of the outline.
    const std::vector<Eigen::Vector2f> p = curved->shape.points;
    const auto [i, j] = *gap;
    const Polyline2D head{{p.begin(), p.begin() + static_cast<std::ptrdiff_t>(i) + 1}, false};
    const Polyline2D tail{{p.begin() + static_cast<std::ptrdiff_t>(j), p.end()}, false};
    Document& doc = w_->document();
    doc.push_edit(edit_delete(strokes(), {curved->id}));
    doc.push_edit(edit_insert(strokes(), head));
    const std::uint64_t a = strokes().next_id - 1;
    doc.push_edit(edit_insert(strokes(), tail));
    const std::uint64_t b = strokes().next_id - 1;
    const StrokeSet before = strokes();
    const auto pa = clear_point(strokes(), *find(strokes(), a), 4);
    const auto pb = clear_point(strokes(), *find(strokes(), b), 4);
    QVERIFY(pa && pb);
    use(Tool::Merge);
    click(*pa);
    click(*pb);
    QCOMPARE(strokes().strokes.size(), before.strokes.size() - 1);
    QVERIFY(!find(strokes(), a) && !find(strokes(), b));
    const Stroke* merged = find(strokes(), strokes().next_id - 1);
    QVERIFY(merged);
    for (const auto& q : merged->shape.points)
      QVERIFY2(near_ink(ink, q),
               qPrintable(QString("(%1, %2) is off the ink").arg(q.x()).arg(q.y())));
    // The bridge: the merged points between the head's and the tail's own.
    const auto& m = merged->shape.points;
    float off_chord = 0.0f;
    for (std::size_t k = head.points.size(); k + tail.points.size() < m.size(); ++k)
      off_chord = std::max(off_chord, distance_to_chord(m[k], p[i], p[j]));
    QVERIFY2(off_chord >= 2.0f, "the bridge is the straight chord");
    doc.undo_stack()->undo();
    QVERIFY(strokes() == before);
    for (int k = 0; k < 3; ++k) doc.undo_stack()->undo();
  }

  // Over blank paper the merge asks: Cancel leaves the strokes, Straight bridge merges; Shift
  // merges straight without asking.
  void mergeOverBlankPaperAsksForAStraightBridge() {
    Document& doc = w_->document();
    const Eigen::Vector2f o = empty_box(doc.project());
    QVERIFY(o.x() > 0);
    doc.push_edit(edit_insert(strokes(), Polyline2D{{o, o + Eigen::Vector2f(40, 0)}, false}));
    const std::uint64_t a = strokes().next_id - 1;
    doc.push_edit(edit_insert(
        strokes(), Polyline2D{{o + Eigen::Vector2f(80, 0), o + Eigen::Vector2f(120, 0)}, false}));
    const StrokeSet before = strokes();
    const int steps = doc.undo_stack()->count();
    use(Tool::Merge);
    bool asked = false;
    answer_bridge_prompt(asked, false);
    click(o + Eigen::Vector2f(20, 0));
    click(o + Eigen::Vector2f(100, 0));
    QVERIFY(asked);
    QVERIFY(strokes() == before);
    QCOMPARE(doc.undo_stack()->count(), steps);
    asked = false;
    answer_bridge_prompt(asked, true);
    click(o + Eigen::Vector2f(20, 0));
    click(o + Eigen::Vector2f(100, 0));
    QVERIFY(asked);
    QCOMPARE(strokes().strokes.size(), before.strokes.size() - 1);
    QVERIFY(!find(strokes(), a));
    const Stroke& merged = *find(strokes(), strokes().next_id - 1);
    for (const auto& q : merged.shape.points) QVERIFY(std::abs(q.y() - o.y()) < 1e-3f);
    doc.undo_stack()->undo();
    QVERIFY(strokes() == before);
    // Shift+click on the second stroke: straight, no prompt (one would be closed and noted).
    asked = false;
    answer_bridge_prompt(asked, false);
    click(o + Eigen::Vector2f(20, 0));
    QTest::mouseClick(w_->canvas(), Qt::LeftButton, Qt::ShiftModifier,
                      w_->canvas()->to_widget(o + Eigen::Vector2f(100, 0)).toPoint());
    QTest::qWait(200);
    QVERIFY(!asked);
    QCOMPARE(strokes().strokes.size(), before.strokes.size() - 1);
    doc.undo_stack()->undo();
    for (int k = 0; k < 2; ++k) doc.undo_stack()->undo();
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(StrokeCanvasTest)
#include "test_stroke_canvas.moc"
