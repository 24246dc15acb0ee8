// The 3D model view (ui/model_view.hpp): a real mouse drag orbits the model, and Extract uses the
// viewpoint it shows.
#include <QSignalSpy>
#include <QTest>

#include "tests/ui/window_fixture.hpp"

using namespace suiboku;
using namespace suiboku::ui;
using namespace suiboku::ui::testing;

class ModelViewTest : public BunnyWindowTest {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(open_bunny()); }

  void orbitsTheModelAndExtractsTheNewView() {
    ModelView* m = w_->model_view();
    QVERIFY(m->has_mesh());
    const double az = m->view().azimuth_deg;
    const QPoint c = m->rect().center();
    QTest::mousePress(m, Qt::LeftButton, {}, c);
    QTest::mouseMove(m, c + QPoint(40, 0));
    QTest::mouseMove(m, c + QPoint(80, 10));
    QTest::mouseRelease(m, Qt::LeftButton, {}, c + QPoint(80, 10));
    QVERIFY(std::abs(m->view().azimuth_deg - az) > 10.0);
    const double orbit_ms = m->last_render_ms();
    qInfo("model view re-render %.1f ms", orbit_ms);
    QSignalSpy done(w_->extract_job(), &ExtractJob::done);
    w_->extract();
    QVERIFY(done.wait(180000));
    QVERIFY(w_->document().project().orbit);
    QCOMPARE(w_->document().project().orbit->azimuth_deg, m->view().azimuth_deg);
    QVERIFY(w_->document().strokes().strokes.size() > 10);
  }

  void theWheelZoomsAndARightDragPans() {
    ModelView* m = w_->model_view();
    const double zoom = m->zoom();
    QWheelEvent wheel(QPointF(m->rect().center()), m->mapToGlobal(QPointF(m->rect().center())), {},
                      QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(m, &wheel);
    QVERIFY(m->zoom() > zoom);
    const Eigen::Vector2d pan = m->pan();
    const QPoint c = m->rect().center();
    QTest::mousePress(m, Qt::RightButton, {}, c);
    QTest::mouseMove(m, c + QPoint(30, 0));
    QTest::mouseRelease(m, Qt::RightButton, {}, c + QPoint(30, 0));
    QVERIFY(m->pan().x() > pan.x());
    QCOMPARE(m->pan().y(), pan.y());
  }

  void cleanupTestCase() { close(); }
};

QTEST_MAIN(ModelViewTest)
#include "test_model_view.moc"
