#include "dobot/sim_session.hpp"

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/base/error.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/image_io.hpp"
#include "core/planning/robot_paper.hpp"
#include "dobot/pty.hpp"

namespace suiboku::dobot {
namespace {

void point_link_at(const std::string& link, const std::string& target) {
  if (link.empty()) return;
  // A new symlink renamed over the old: a client never sees the link missing.
  const std::string tmp = link + ".new";
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  std::filesystem::create_symlink(target, tmp, ec);
  if (!ec) std::filesystem::rename(tmp, link, ec);
  if (ec) throw file_error(link, "cannot make the link: " + ec.message());
}

}  // namespace

void write_paper(const SimSessionOptions& o, const std::vector<ExecutedCommand>& trace) {
  if (o.paper_png.empty() && o.photo_jpg.empty()) return;
  const BrushTruth truth = o.brush ? *o.brush : truth_from_calibration(o.calibration);
  const std::vector<BrushStroke> strokes = paint_trace(trace, o.calibration, truth, o.painter);
  PaintingOptions po;
  po.paper = robot_paper_layout(o.calibration);
  po.seed = o.seed;
  if (!o.paper_png.empty()) {
    po.dpi = o.dpi;
    write_png(o.paper_png, render_painting(strokes, po));
  }
  if (!o.photo_jpg.empty()) {
    po.dpi = o.photo_dpi;
    PhonePhotoOptions photo = o.photo;
    photo.seed = o.seed;
    write_jpeg(o.photo_jpg, phone_photo(render_painting(strokes, po), photo).image,
               o.photo_quality);
  }
}

std::string trace_to_json(const std::vector<ExecutedCommand>& trace) {
  nlohmann::json t = nlohmann::json::array();
  for (const auto& e : trace)
    t.push_back({{"index", e.index},
                 {"id", e.id},
                 {"start_s", e.start_s},
                 {"end_s", e.end_s},
                 {"from", {e.from.x(), e.from.y(), e.from.z()}},
                 {"to", {e.to.x(), e.to.y(), e.to.z()}},
                 {"moved", e.moved},
                 {"interrupted", e.interrupted},
                 {"alarm", e.alarm}});
  return nlohmann::json{{"dobot_sim_trace", 1}, {"commands", t}}.dump(1) + "\n";
}

std::vector<BrushStroke> paint_trace(const std::vector<ExecutedCommand>& trace,
                                     const Calibration& c, const SimPainterOptions& o) {
  return paint_trace(trace, c, truth_from_calibration(c), o);
}

std::vector<BrushStroke> paint_trace(const std::vector<ExecutedCommand>& trace,
                                     const Calibration& c, const BrushTruth& truth,
                                     const SimPainterOptions& o) {
  SimPainter painter(c, truth, o);
  for (const ExecutedCommand& e : trace) {
    if (e.alarm >= 0) continue;  // refused: the arm did not move
    painter.move(e.from, e.to, e.start_s, e.end_s);
  }
  return painter.strokes();
}

void run_sim_session(const SimSessionOptions& o, const std::atomic<bool>& stop, std::ostream& out) {
  SimOptions device = o.device;
  device.limits = o.calibration.limits;
  SimulatedDobot sim(device);
  FaultyWire wire(o.wire);
  auto pty = std::make_unique<PseudoTerminal>();
  point_link_at(o.link, pty->slave_path());
  out << (o.link.empty() ? pty->slave_path() : o.link) << std::endl;
  bool disconnected = false;
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  const auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  while (!stop) {
    const double wait_s = std::min(0.002, wire.next_due_in(wall()));
    const auto bytes = pty->read(static_cast<int>(std::ceil(wait_s * 1000.0)));
    const auto now = std::chrono::steady_clock::now();
    sim.advance(std::chrono::duration<double>(now - last).count() * o.time_scale);
    last = now;
    if (!bytes.empty()) wire.from_device(sim.receive(wire.to_device(bytes)), wall());
    const auto due = wire.due(wall());
    if (!due.empty()) pty->write(due);
    if (o.disconnect_after && !disconnected && sim.taken_index() >= o.disconnect_after) {
      disconnected = true;  // the cable is pulled and plugged back in
      // The link points at the new port before the old one closes, so a client that sees its
      // port hang up and reopens the link at once finds the new one.
      auto plugged = std::make_unique<PseudoTerminal>();
      point_link_at(o.link, plugged->slave_path());
      pty = std::move(plugged);
      out << (o.link.empty() ? pty->slave_path() : o.link) << std::endl;
    }
  }
  if (!o.trace_json.empty()) write_file_atomically(o.trace_json, trace_to_json(sim.trace()));
  write_paper(o, sim.trace());
  pty.reset();
  if (!o.link.empty()) std::filesystem::remove(o.link);
}

}  // namespace suiboku::dobot
