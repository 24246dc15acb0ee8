#include "core/calibration/calibration_sheet.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "core/base/fixed_text.hpp"
#include "core/io/json_fields.hpp"
#include "core/planning/stroke_order.hpp"

namespace suiboku {
namespace {

using nlohmann::json;

// The layout is drawn for a 120 × 100 mm sheet (the default paper) and scaled to the paper.
constexpr double kLayoutW = 120.0, kLayoutH = 100.0;

std::vector<Eigen::Vector2d> six_turn_curve(double sx, double sy) {
  std::vector<Eigen::Vector2d> c;
  for (int i = 0; i <= 176; ++i) {  // 88 mm every half millimetre, three periods
    const double u = 16.0 + 0.5 * i;
    c.emplace_back(sx * u, sy * (85.0 + 4.0 * std::sin(2.0 * M_PI * 3.0 * (u - 16.0) / 88.0)));
  }
  return c;
}

// A path of the sheet, painted in thick ink, without its points yet.
RobotPath sheet_path(std::uint64_t id) {
  RobotPath p;
  p.id = id;
  p.style.ink = InkStyle::NoutanThick;
  return p;
}

RobotPath straight_path(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double descent,
                        const Calibration& c, const PaperPlane& plane, std::uint64_t id) {
  RobotPath p = sheet_path(id);
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm())));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d xy = sheet_to_robot(a + (b - a) * (static_cast<double>(i) / n), c);
    p.points.emplace_back(xy.x(), xy.y(), plane.z(xy) - descent);
    p.width_mm.push_back(1.0);
  }
  return p;
}

// A mark: a disc filled by an Archimedean spiral out to kMarkSpiralMm, its turns closer than
// any brush is narrow, so that the mark is a disc about 2 · kMarkSpiralMm plus one brush width
// across on every brush — far larger than the dots the probing's touches leave, yet clear of the
// sheet's edge on a brush that spreads wide (a dab pressed deep enough to be seen is neither).
constexpr double kMarkSpiralMm = 2.0, kMarkPitchMm = 0.35, kMarkStepMm = 0.3;

RobotPath mark_path(const Eigen::Vector2d& centre, double descent, const Calibration& c,
                    const PaperPlane& plane, std::uint64_t id) {
  RobotPath p = sheet_path(id);
  const double k = kMarkPitchMm / (2.0 * M_PI);  // r = k θ
  for (double theta = 0.0; k * theta <= kMarkSpiralMm;) {
    const double r = k * theta;
    const Eigen::Vector2d xy =
        sheet_to_robot(centre + r * Eigen::Vector2d(std::cos(theta), std::sin(theta)), c);
    p.points.emplace_back(xy.x(), xy.y(), plane.z(xy) - descent);
    p.width_mm.push_back(1.0);
    theta += kMarkStepMm / std::max(r, kMarkStepMm);  // about kMarkStepMm along the spiral
  }
  return p;
}

Eigen::Vector2d pair(const json& v, const Fields& f, const std::string& key) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
      !std::isfinite(v[0].get<double>()) || !std::isfinite(v[1].get<double>()))
    throw f.error(key, "must be [u_mm, v_mm]");
  return {v[0].get<double>(), v[1].get<double>()};
}

json pair_json(const Eigen::Vector2d& p) {
  return json::array({p.x(), p.y()});
}

void check_descent(double d, const Calibration& c) {
  if (!(d > 0.0 && d <= c.max_descent_mm))
    throw Error("descent " + std::to_string(d) +
                " mm is not in (0, max_descent_mm = " + std::to_string(c.max_descent_mm) + "]");
}

void corner_marks(CalibrationSheet& s, double sx, double sy) {
  const std::pair<const char*, Eigen::Vector2d> corners[4] = {{"top-left", {6, 6}},
                                                              {"top-right", {114, 6}},
                                                              {"bottom-right", {114, 94}},
                                                              {"bottom-left", {6, 94}}};
  for (const auto& [name, at] : corners) s.marks.push_back({name, {sx * at.x(), sy * at.y()}});
}

// The lag sheet's strokes (see the header): per descent ±u from one centre, ±v from another.
void lag_strokes(CalibrationSheet& s, const SheetOptions& o, double sx, double sy) {
  const std::vector<double>& d = o.lag_descents_mm;
  if (d.size() != 3 || !(d[0] < d[1] && d[1] < d[2]))
    throw Error("the lag sheet takes three increasing descents");
  if (!(o.lag_stroke_mm >= 10.0 && o.lag_stroke_mm <= 24.0))
    throw Error("the lag sheet's strokes must be 10 to 24 mm long");
  for (const double x : d) check_descent(x, s.calibration);
  const Eigen::Vector2d u_centre[3] = {{60, 6}, {90.5, 18.5}, {31.5, 18.5}};
  const Eigen::Vector2d v_centre[3] = {{60, 56}, {8, 56}, {111.5, 56}};
  const double g = 1.5, l = o.lag_stroke_mm;
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector2d cu(sx * u_centre[i].x(), sy * u_centre[i].y()),
        cv(sx * v_centre[i].x(), sy * v_centre[i].y());
    for (const Eigen::Vector2d& e : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0)})
      s.lag_strokes.push_back({d[i], cu + g * e, cu + (g + l) * e});
    for (const Eigen::Vector2d& e : {Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)})
      s.lag_strokes.push_back({d[i], cv + g * e, cv + (g + l) * e});
  }
}

CalibrationSheet layout_lag_sheet(const Calibration& c, const SheetOptions& o) {
  CalibrationSheet s;
  s.width_mm = c.paper.y_max - c.paper.y_min;
  s.height_mm = c.paper.x_max - c.paper.x_min;
  if (s.width_mm < kLayoutW || s.height_mm < kLayoutH)
    throw Error("the lag sheet needs a paper of at least 120 × 100 mm");
  const double sx = s.width_mm / kLayoutW, sy = s.height_mm / kLayoutH;
  s.calibration = c;
  corner_marks(s, sx, sy);
  lag_strokes(s, o, sx, sy);
  s.curve_mm = six_turn_curve(sx, sy);
  s.mark_descent_mm = o.mark_descent_mm;
  s.curve_descent_mm = o.lag_descents_mm.front();  // deep enough that the curve's corners show
  return s;
}

json strokes_json(const std::vector<SheetStroke>& strokes) {
  json a = json::array();
  for (const SheetStroke& st : strokes)
    a.push_back({{"descent_mm", st.descent_mm},
                 {"from_mm", pair_json(st.from_mm)},
                 {"to_mm", pair_json(st.to_mm)}});
  return a;
}

std::vector<SheetStroke> parse_strokes(const Fields& f, const std::string& key,
                                       const std::string& src, std::size_t lo, std::size_t hi) {
  const json& strokes = f.array(key);
  if (strokes.size() < lo || strokes.size() > hi)
    throw f.error(key, "must hold " + std::to_string(lo) + " to " + std::to_string(hi));
  std::vector<SheetStroke> out;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const Fields st(strokes[i], src, key + "[" + std::to_string(i) + "]");
    out.push_back({st.number("descent_mm", 0.0, 60.0), pair(st.get("from_mm"), st, "from_mm"),
                   pair(st.get("to_mm"), st, "to_mm")});
    if ((out.back().to_mm - out.back().from_mm).norm() < 1.0)
      throw st.error("to_mm", "must be at least 1 mm from from_mm");
  }
  return out;
}

}  // namespace

Eigen::Vector2d sheet_to_robot(const Eigen::Vector2d& paper_mm, const Calibration& c) {
  return {paper_mm.y() + c.paper.x_min, paper_mm.x() + c.paper.y_min};
}

void check_sheet_fits(const PaperRect& paper) {
  const double w = paper.y_max - paper.y_min, h = paper.x_max - paper.x_min;
  if (w < 80.0 || h < 80.0)
    throw Error("the calibration sheet needs a paper of at least 80 × 80 mm; the corners span " +
                fixed_text(w) + " × " + fixed_text(h) + " mm");
}

std::vector<double> fine_descents(const Calibration& c) {
  constexpr int kCount = 10;
  constexpr double kShallowest = 0.5;
  const double deepest = std::max(c.max_descent_mm, 2.0 * kShallowest);
  std::vector<double> d;
  for (int i = 0; i < kCount; ++i) {
    const double t = static_cast<double>(i) / (kCount - 1);
    d.push_back(std::round(kShallowest * std::pow(deepest / kShallowest, t) * 20.0) / 20.0);
  }
  d.back() = std::min(d.back(), c.max_descent_mm);
  return d;
}

std::vector<double> paper_table_descents() {
  return {2, 4, 6, 8, 10, 12, 14, 16, 18};
}

CalibrationSheet layout_calibration_sheet(const Calibration& c, const SheetOptions& given) {
  if (given.lag) return layout_lag_sheet(c, given);
  SheetOptions o = given;
  if (o.descents_mm.empty()) o.descents_mm = fine_descents(c);
  CalibrationSheet s;
  s.width_mm = c.paper.y_max - c.paper.y_min;
  s.height_mm = c.paper.x_max - c.paper.x_min;
  check_sheet_fits(c.paper);
  const std::size_t n = o.descents_mm.size();
  if (n < 2 || n > 10) throw Error("the calibration sheet takes 2 to 10 descents");
  for (const double d : o.descents_mm) check_descent(d, c);
  const double sx = s.width_mm / kLayoutW, sy = s.height_mm / kLayoutH;
  corner_marks(s, sx, sy);
  const std::size_t n1 = (n + 1) / 2, n2 = n - n1;
  const double pitch = n1 > 1 ? 80.0 / static_cast<double>(n1 - 1) : 0.0;
  const double length = std::min(o.stroke_mm, 14.0);
  for (std::size_t i = 0; i < n; ++i) {
    const bool second = i >= n1;
    const std::size_t k = second ? i - n1 : i;
    const double shift = second && n2 < n1 ? 0.5 : 0.0;
    const double u = n1 > 1 ? 20.0 + (static_cast<double>(k) + shift) * pitch : 60.0;
    const double v0 = second ? 53.0 : 20.0;
    s.strokes.push_back({o.descents_mm[i], {sx * u, sy * v0}, {sx * u, sy * (v0 + length)}});
  }
  s.curve_mm = six_turn_curve(sx, sy);
  s.mark_descent_mm = o.mark_descent_mm;
  s.curve_descent_mm = o.curve_descent_mm;
  s.calibration = c;
  return s;
}

RobotProgram calibration_sheet_program(const CalibrationSheet& s) {
  Calibration c = s.calibration;
  c.lag = {};  // painted as commanded: what the sheet measures is the lag itself
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  std::vector<RobotPath> paths;
  std::uint64_t id = 1;
  for (const SheetMark& m : s.marks)
    paths.push_back(mark_path(m.centre_mm, s.mark_descent_mm, c, plane, id++));
  for (const SheetStroke& st : s.strokes)
    paths.push_back(straight_path(st.from_mm, st.to_mm, st.descent_mm, c, plane, id++));
  for (const SheetStroke& st : s.lag_strokes)
    paths.push_back(straight_path(st.from_mm, st.to_mm, st.descent_mm, c, plane, id++));
  RobotPath curve = sheet_path(id++);
  for (const Eigen::Vector2d& q : s.curve_mm) {
    const Eigen::Vector2d xy = sheet_to_robot(q, c);
    curve.points.emplace_back(xy.x(), xy.y(), plane.z(xy) - s.curve_descent_mm);
    curve.width_mm.push_back(1.0);
  }
  paths.push_back(std::move(curve));
  ProgramOptions o;
  o.dip_every_stroke = true;
  o.compensate_lag = false;  // and never led, whatever the options default to
  InkedMotions inked = ink_paths(paths, artist_order(paths.size()), c, plane, o);
  time_motions(inked.motions, c);
  check_program(inked.motions, c, plane);
  RobotProgram prog;
  prog.motions = std::move(inked.motions);
  prog.summary.strokes = inked.strokes;
  prog.summary.dips = inked.dips;
  prog.summary.drawn_mm = inked.drawn_mm;
  for (const Motion& m : prog.motions) prog.summary.time_s += m.duration_s;
  return prog;
}

std::string sheet_to_json(const CalibrationSheet& s) {
  json marks = json::array(), curve = json::array();
  for (const SheetMark& m : s.marks)
    marks.push_back({{"name", m.name}, {"centre_mm", pair_json(m.centre_mm)}});
  for (const Eigen::Vector2d& p : s.curve_mm) curve.push_back(pair_json(p));
  json j{{"suiboku_calibration_sheet", 1},
         {"paper_mm", {s.width_mm, s.height_mm}},
         {"marks", marks},
         {"mark_descent_mm", s.mark_descent_mm},
         {"strokes", strokes_json(s.strokes)},
         {"curve", {{"descent_mm", s.curve_descent_mm}, {"points_mm", curve}}},
         {"calibration", json::parse(calibration_to_json(s.calibration))}};
  if (!s.lag_strokes.empty()) j["lag_strokes"] = strokes_json(s.lag_strokes);
  return j.dump(1) + "\n";
}

CalibrationSheet parse_sheet(const std::string& text, const std::string& src) {
  const json j = parse_json_document(text, src);
  const Fields f(j, src, "");
  if (f.integer("suiboku_calibration_sheet", 0, 1000) != 1)
    throw f.error("suiboku_calibration_sheet", "must be 1 (the only version this Suiboku reads)");
  CalibrationSheet s;
  const Eigen::Vector2d paper = pair(f.get("paper_mm"), f, "paper_mm");
  s.width_mm = paper.x();
  s.height_mm = paper.y();
  if (!(s.width_mm >= 80.0 && s.height_mm >= 80.0 && s.width_mm <= 2000.0 && s.height_mm <= 2000.0))
    throw f.error("paper_mm", "must be at least 80 × 80 mm and at most 2000 × 2000 mm");
  const json& marks = f.array("marks");
  const char* names[4] = {"top-left", "top-right", "bottom-right", "bottom-left"};
  if (marks.size() != 4) throw f.error("marks", "must hold the four corner marks");
  for (std::size_t i = 0; i < 4; ++i) {
    try {  // named by its index and by its place on the sheet
      const Fields m(marks[i], src, "marks[" + std::to_string(i) + "]");
      if (m.string("name") != names[i]) throw m.error("name", std::string("must be ") + names[i]);
      s.marks.push_back({names[i], pair(m.get("centre_mm"), m, "centre_mm")});
    } catch (const Error& e) {
      throw Error(std::string(e.what()) + " (the " + names[i] + " mark)");
    }
  }
  s.mark_descent_mm = f.number("mark_descent_mm", 0.0, 60.0);
  // A lag sheet has no width strokes; a width sheet (and any older sheet file) no lag strokes.
  if (f.has("lag_strokes")) s.lag_strokes = parse_strokes(f, "lag_strokes", src, 1, 24);
  s.strokes = parse_strokes(f, "strokes", src, s.lag_strokes.empty() ? 2 : 0, 10);
  const Fields curve = f.object("curve");
  s.curve_descent_mm = curve.number("descent_mm", 0.0, 60.0);
  for (const json& p : curve.array("points_mm")) s.curve_mm.push_back(pair(p, curve, "points_mm"));
  f.object("calibration");  // an object, or the error names the field
  s.calibration = parse_calibration(j.at("calibration").dump(), src + ": calibration");
  return s;
}

}  // namespace suiboku
