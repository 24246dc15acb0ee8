// What the GUI tests share: a main window on the offscreen platform with the bunny extracted, and
// the geometric look-ups the tests click with (a stroke by id, a point on a stroke no other stroke
// comes near, an empty box of paper).
#pragma once

#include <QCoreApplication>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <memory>
#include <optional>

#include "core/pipeline/project.hpp"
#include "core/strokes/stroke_picking.hpp"
#include "ui/main_window.hpp"

namespace suiboku::ui::testing {

inline const Stroke* find(const StrokeSet& s, std::uint64_t id) {
  for (const Stroke& k : s.strokes)
    if (k.id == id) return &k;
  return nullptr;
}

// A point well inside a stroke, where no other stroke passes within `clear` px.
inline std::optional<Eigen::Vector2f> clear_point(const StrokeSet& set, const Stroke& s,
                                                  float clear) {
  for (std::size_t i = s.shape.points.size() / 4; i < 3 * s.shape.points.size() / 4; ++i) {
    const Eigen::Vector2f p = s.shape.points[i];
    bool alone = true;
    for (const Stroke& o : set.strokes)  // to its segments: a bridged gap is one long segment
      alone &= o.id == s.id || distance_to_stroke(o.shape, p) > clear;
    if (alone) return p;
  }
  return std::nullopt;
}

// The top-left corner of a 160 × 80 px box no line of the painting comes within 12 px of.
inline Eigen::Vector2f empty_box(const Project& p) {
  for (float y = 12; y + 92 < p.camera.height; y += 16)
    for (float x = 12; x + 172 < p.camera.width; x += 16) {
      bool empty = true;
      const auto check = [&](const Eigen::Vector2f& q) {
        empty &= !(q.x() > x - 12 && q.x() < x + 172 && q.y() > y - 12 && q.y() < y + 92);
      };
      for (const Polyline2D& l : p.polylines)
        for (const auto& q : l.points) check(q);
      for (const Stroke& k : p.strokes.strokes)
        for (const auto& q : k.shape.points) check(q);
      if (empty) return {x, y};
    }
  return {0, 0};
}

// Test mode (its own settings and autosave folders), application names, a shown window.
inline std::unique_ptr<MainWindow> shown_window() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName("SuibokuTest");
  QCoreApplication::setApplicationName("suiboku-test");
  auto w = std::make_unique<MainWindow>();
  w->resize(1500, 900);
  w->show();
  if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
  return w;
}

// The window with the shipped bunny opened and extracted; null when that failed.
inline std::unique_ptr<MainWindow> window_with_bunny() {
  auto w = shown_window();
  if (!w) return nullptr;
  QSignalSpy done(w->extract_job(), &ExtractJob::done);
  if (!w->open_path(SUIBOKU_MODELS_DIR "/bunny.ply", true) || !done.wait(180000)) return nullptr;
  return w;
}

// Leaves the window without a save prompt or an autosave left behind.
inline void close_window(std::unique_ptr<MainWindow>& w) {
  if (!w) return;
  w->document().undo_stack()->setClean();
  w.reset();
}

// The base of the tests that work on the window with the bunny extracted: a temporary folder,
// the window, clicks on the canvas at image pixels, tools by name.
class BunnyWindowTest : public QObject {
 protected:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> w_;

  bool open_bunny() { return (w_ = window_with_bunny()) != nullptr; }
  void close() { close_window(w_); }
  void click(const Eigen::Vector2f& image_px) {
    QTest::mouseClick(w_->canvas(), Qt::LeftButton, {},
                      w_->canvas()->to_widget(image_px).toPoint());
  }
  void use(Tool t) { w_->tool_action(t)->trigger(); }
  // How far (image pixels) a clicked point must keep from other strokes for the click to take its
  // own: the canvas's hit tolerance (6 screen pixels) plus the head start a picked and a long
  // stroke get (half a tolerance each), at the canvas's scale, and a pixel to spare.
  float click_clearance() const {
    const Eigen::Vector2f a = w_->canvas()->to_image({0.0, 0.0}),
                          b = w_->canvas()->to_image({12.0, 0.0});
    return std::max(8.0f, (b - a).norm() + 1.0f);
  }
  const StrokeSet& strokes() { return w_->document().strokes(); }
};

}  // namespace suiboku::ui::testing
