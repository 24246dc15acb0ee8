// The live ink preview (ui/ink_preview.hpp): the picked strokes painted on the project's paper at
// 100 dpi, painted anew on every change of the strokes (and only the picked ones), and the arm's
// position drawn over the paper.
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include "core/strokes/stroke_edits.hpp"
#include "tests/support/strokes.hpp"
#include "ui/ink_preview.hpp"

using namespace suiboku;
using namespace suiboku::ui;

namespace {

// The darkest grey of an image: ink is far darker than the paper (about 240, its mottling
// no lower than 150).
int darkest(const QImage& image) {
  int low = 255;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) low = std::min(low, qGray(image.pixel(x, y)));
  return low;
}

std::vector<std::uint64_t> ids_of(const StrokeSet& set) {
  std::vector<std::uint64_t> ids;
  for (const Stroke& s : set.strokes) ids.push_back(s.id);
  return ids;
}

bool reddish(const QColor& c) {
  return c.red() > 150 && c.green() < 100 && c.blue() < 100;
}

}  // namespace

class InkPreviewTest : public QObject {
  Q_OBJECT

 private slots:
  void paintsThePickedStrokesOnTheProjectsPaper() {
    Document doc;
    doc.set_extraction(test::wavy_painting(InkStyle::NoutanThick, 3));
    InkPreview preview(doc);
    // The default sheet, 200 mm square, at 100 dpi: 200 / 25.4 · 100 = 787.4 px.
    QCOMPARE(preview.image().size(), QSize(787, 787));
    QVERIFY(darkest(preview.image()) < 130);  // thick Noutan ink, about 100
    // Another sheet (300 × 150 mm) makes another image: 1181 × 591 px.
    Extraction wide = test::wavy_painting(InkStyle::NoutanThick, 3);
    wide.project.painting.paper = {300.0f, 150.0f, 10.0f};
    doc.set_extraction(wide);
    QCOMPARE(preview.image().size(), QSize(1181, 591));
  }

  void followsEveryEditAndItsUndo() {
    Document doc;
    doc.set_extraction(test::wavy_painting(InkStyle::NoutanThick, 3));
    InkPreview preview(doc);
    const QImage painted = preview.image();
    QSignalSpy rendered(&preview, &InkPreview::rendered);
    doc.push_edit(edit_set_picked(doc.strokes(), ids_of(doc.strokes()), false));
    QCOMPARE(rendered.count(), 1);
    QVERIFY(darkest(preview.image()) > 150);  // nothing picked: bare paper
    QCOMPARE(preview.image().size(), painted.size());
    doc.undo_stack()->undo();
    QCOMPARE(rendered.count(), 2);
    QVERIFY(preview.image() == painted);  // the same strokes, seed and paper: the same painting
    QVERIFY(preview.last_render_ms() > 0.0);
  }

  void theArmIsACrossOverThePaper() {
    Document doc;
    doc.set_extraction(test::wavy_painting(InkStyle::NoutanThick, 1));
    InkPreview preview(doc);
    preview.resize(400, 400);  // the square sheet fills it: 2 widget px per mm
    QVERIFY(!preview.arm());
    QVERIFY(!reddish(preview.grab().toImage().pixelColor(205, 100)));
    preview.set_arm(QPointF(100.0, 50.0));  // mm: widget (200, 100)
    QCOMPARE(*preview.arm(), QPointF(100.0, 50.0));
    const QImage shown = preview.grab().toImage();
    QVERIFY(reddish(shown.pixelColor(205, 100)));  // on the cross's arms
    QVERIFY(reddish(shown.pixelColor(200, 95)));
    QVERIFY(!reddish(shown.pixelColor(230, 130)));  // and only there
    preview.set_arm(std::nullopt);
    QVERIFY(!reddish(preview.grab().toImage().pixelColor(205, 100)));
  }
};

QTEST_MAIN(InkPreviewTest)
#include "test_ink_preview.moc"
