// The up-axis choice (ui/up_axis_box.hpp): Auto and the six axes; a reopened project's axis shown
// without counting as a choice; in the window, a teapot stored z-up opens upright under Auto (the
// guess named beside it), and choosing +y turns the model view and the next extraction.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <fstream>

#include "core/mesh/mesh_io.hpp"
#include "ui/main_window.hpp"
#include "ui/up_axis_box.hpp"

using namespace suiboku;
using namespace suiboku::ui;

class UpAxisBoxTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  // The shipped teapot stored z-up: (x, y, z) → (x, −z, y), as an OBJ.
  QString z_up_teapot() {
    const Mesh m = load_mesh(SUIBOKU_MODELS_DIR "/teapot.ply");
    const QString path = dir_.filePath("teapot_z_up.obj");
    std::ofstream out(path.toStdString());
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
      out << "v " << m.V(v, 0) << ' ' << -m.V(v, 2) << ' ' << m.V(v, 1) << '\n';
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      out << "f " << m.F(f, 0) + 1 << ' ' << m.F(f, 1) + 1 << ' ' << m.F(f, 2) + 1 << '\n';
    return path;
  }

 private slots:
  void offersAutoAndTheSixAxes() {
    UpAxisBox box;
    QCOMPARE(box.count(), 7);
    QVERIFY(!box.choice().has_value());
    QSignalSpy chosen(&box, &UpAxisBox::chosen);
    box.show_axis(UpAxis::PosZ);
    QCOMPARE(box.choice(), std::optional<UpAxis>(UpAxis::PosZ));
    QCOMPARE(chosen.count(), 0);  // shown, not chosen
    box.setCurrentIndex(box.findText("−x"));
    emit box.activated(box.currentIndex());
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(box.choice(), std::optional<UpAxis>(UpAxis::NegX));
  }

  void aZUpModelOpensUprightAndAChosenAxisTurnsTheView() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy done(w.extract_job(), &ExtractJob::done);
    QVERIFY(w.open_path(z_up_teapot(), true));
    QVERIFY(done.wait(180000));
    const auto& orbit = w.document().project().orbit;
    QVERIFY(orbit.has_value());
    QCOMPARE(orbit->up, UpAxis::PosZ);  // Auto: the guess, as `paint --up auto` makes it
    QCOMPARE(w.model_view()->view().up, UpAxis::PosZ);
    QCOMPARE(w.up_axis_box()->currentText(), QString("Auto (+z)"));
    // +y chosen: the model view turns at once, Extract draws it.
    UpAxisBox* box = w.up_axis_box();
    box->setCurrentIndex(box->findText("+y"));
    emit box->activated(box->currentIndex());
    QCOMPARE(w.model_view()->view().up, UpAxis::PosY);
    w.extract();
    QVERIFY(done.wait(180000));
    QCOMPARE(w.document().project().orbit->up, UpAxis::PosY);
    w.document().undo_stack()->setClean();
  }
};

QTEST_MAIN(UpAxisBoxTest)
#include "test_up_axis_box.moc"
