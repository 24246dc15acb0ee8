// The document (ui/document.hpp) without a window: an extraction in, μ re-splits as core's
// resplit() says, one undo step that restores the exact painting, save and reopen.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "core/base/error.hpp"
#include "core/pipeline/extraction.hpp"
#include "core/pipeline/resplit.hpp"
#include "ui/document.hpp"

using namespace suiboku;
using namespace suiboku::ui;

class DocumentTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  Extraction extraction_;

 private slots:
  void initTestCase() {
    ExtractRequest r;
    r.mesh_path = SUIBOKU_MODELS_DIR "/bunny.ply";
    r.view.width = r.view.height = 320;
    r.options.simplifier = SimplifierMode::None;
    auto e = extract(r);
    QVERIFY(e);
    extraction_ = std::move(*e);
  }

  void setMuIsCoresResplitAsOneUndoStep() {
    Document doc;
    QSignalSpy changed(&doc, &Document::strokes_changed);
    doc.set_extraction(extraction_);
    QVERIFY(doc.can_split());
    QVERIFY(doc.modified());  // a new extraction is unsaved
    const StrokeSet before = doc.strokes();
    const Resplit expected =
        resplit(doc.project(), *extraction_.vectorization, extraction_.layers.mask, 60.0f);
    doc.set_mu(60.0f);
    QCOMPARE(doc.undo_stack()->count(), 2);  // the extraction is a step too
    QCOMPARE(doc.project().options.vectorize.mu, 60.0f);
    QVERIFY(doc.project().polylines == expected.polylines);
    StrokeSet applied = before;
    apply(applied, expected.edit);
    QVERIFY(doc.strokes() == applied);
    doc.undo_stack()->undo();
    QVERIFY(doc.strokes() == before);
    QCOMPARE(doc.project().options.vectorize.mu, extraction_.project.options.vectorize.mu);
    QVERIFY(changed.count() >= 3);
  }

  void savesReopensAndCannotSplitWithoutTheLayers() {
    Document doc;
    doc.set_extraction(extraction_);
    const std::filesystem::path file = dir_.filePath("d.suiboku").toStdString();
    doc.save(file);
    QVERIFY(!doc.modified());
    QCOMPARE(doc.file(), file);
    Document other;
    other.open_project(file);
    QVERIFY(other.strokes() == doc.strokes());
    QVERIFY(!other.can_split());  // a reopened project has no vectorization until extracted
    const StrokeSet before = other.strokes();
    other.set_mu(80.0f);
    QCOMPARE(other.undo_stack()->count(), 0);
    QVERIFY(other.strokes() == before);
    // A bad file changes nothing.
    QVERIFY_THROWS_EXCEPTION(Error,
                             other.open_project(dir_.filePath("missing.suiboku").toStdString()));
    QVERIFY(other.strokes() == before);
  }
};

QTEST_MAIN(DocumentTest)
#include "test_document.moc"
