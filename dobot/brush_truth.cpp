#include "dobot/brush_truth.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "core/io/json_fields.hpp"
#include "core/io/text_file.hpp"

namespace suiboku {
namespace {

using nlohmann::json;

constexpr double kDegree = M_PI / 180.0;

std::vector<DescentSample> width_table(const Fields& f) {
  const json& a = f.array("width_table");
  std::vector<DescentSample> t;
  for (const json& p : a) {
    const std::string entry = "width_table[" + std::to_string(t.size()) + "]";
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
        !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
      throw field_error(f.file(), entry, "must be [descent_mm, width_mm]");
    const DescentSample d{p[0].get<double>(), p[1].get<double>()};
    if (d.descent_mm < 0.0 || d.descent_mm > 60.0 || d.width_mm < 0.0 || d.width_mm > 60.0)
      throw field_error(f.file(), entry, "descent and width must lie in [0, 60] mm");
    if (!t.empty() && !(d.descent_mm > t.back().descent_mm && d.width_mm >= t.back().width_mm))
      throw field_error(f.file(), entry,
                        "descents must increase and widths never decrease from the entry before "
                        "(a deeper brush paints no narrower)");
    t.push_back(d);
  }
  if (t.size() < 2) throw f.error("width_table", "needs at least two entries");
  if (t.back().width_mm <= t.front().width_mm)
    throw f.error("width_table", "the widths must not all be the same");
  return t;
}

InkStone stone(const Fields& parent, const std::string& key, const InkStone& fallback) {
  if (!parent.has(key)) return fallback;
  const Fields s = parent.object(key);
  const json& c = s.array("centre");
  if (c.size() != 2 || !c[0].is_number() || !c[1].is_number())
    throw s.error("centre", "must be [x, y]");
  return {{c[0].get<double>(), c[1].get<double>()},
          s.number("radius_mm", 1.0, 200.0),
          s.number("surface_z_mm", -300.0, 300.0)};
}

TrueLag true_lag(const Fields& parent) {
  const Fields f = parent.object("lag");
  TrueLag l;
  const json& a = f.array("table");
  for (const json& p : a) {
    const std::string entry = "table[" + std::to_string(l.table.size()) + "]";
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
        !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
      throw f.error(entry, "must be [descent_mm, lag_mm]");
    const double d = p[0].get<double>(), lag = p[1].get<double>();
    if (d < 0.0 || d > 60.0 || lag < 0.0 || lag > 30.0)
      throw f.error(entry, "the descent must lie in [0, 60] mm and the lag in [0, 30] mm");
    if (!l.table.empty() && !(d > l.table.back().first))
      throw f.error(entry, "descents must increase from the entry before");
    l.table.emplace_back(d, lag);
  }
  if (l.table.empty()) throw f.error("table", "needs at least one entry");
  if (f.has("relax_ratio")) l.relax_ratio = f.number("relax_ratio", 0.05, 20.0);
  if (f.has("droplet_tail")) l.droplet_tail = f.number("droplet_tail", 0.0, 3.0);
  return l;
}

Eigen::Vector2d sheet_centre(const Calibration& c) {
  return {0.5 * (c.paper.x_min + c.paper.x_max), 0.5 * (c.paper.y_min + c.paper.y_max)};
}

}  // namespace

double BrushTruth::width_at(double descent_mm) const {
  if (descent_mm < 0.0) return 0.0;
  if (width_table.empty()) return std::max((descent_mm - linear.b) / linear.w, 0.0);
  const auto& t = width_table;
  std::size_t i = 1;
  while (i + 1 < t.size() && t[i].descent_mm < descent_mm) ++i;
  if (descent_mm >= t.back().descent_mm) return t.back().width_mm;
  const DescentSample &p = t[i - 1], &q = t[i];
  const double u = (descent_mm - p.descent_mm) / (q.descent_mm - p.descent_mm);
  return std::max(p.width_mm + u * (q.width_mm - p.width_mm), 0.0);
}

double TrueLag::lag_at(double descent_mm) const {
  if (table.empty()) return 0.0;
  if (descent_mm <= table.front().first) return table.front().second;
  if (descent_mm >= table.back().first) return table.back().second;
  std::size_t i = 1;
  while (table[i].first < descent_mm) ++i;
  const auto &p = table[i - 1], &q = table[i];
  return p.second + (descent_mm - p.first) / (q.first - p.first) * (q.second - p.second);
}

BrushTruth truth_from_calibration(const Calibration& c) {
  BrushTruth t;
  t.linear = fit_descent(c.descent_table);
  t.paper = fit_paper_plane(c.paper_probes);
  t.light = c.light;
  t.thick = c.thick;
  return t;
}

BrushTruth parse_brush_truth(const std::string& text, const std::string& source,
                             const Calibration& c) {
  const json j = parse_json_document(text, source);
  const Fields f(j, source, "");
  if (f.integer("suiboku_brush", 0, 1000) != 1)
    throw f.error("suiboku_brush", "must be 1 (the only version this Suiboku reads)");
  BrushTruth t = truth_from_calibration(c);
  t.width_table = width_table(f);
  if (f.has("tip_mm")) t.tip_mm = f.number("tip_mm", -50.0, 50.0);
  if (f.has("paper")) {
    const Fields p = f.object("paper");
    const Eigen::Vector2d m = sheet_centre(c);
    const double z = p.has("z_mm") ? p.number("z_mm", -300.0, 300.0) : t.paper.z(m);
    const double tx = p.has("tilt_x_deg") ? p.number("tilt_x_deg", -10.0, 10.0) : 0.0;
    const double ty = p.has("tilt_y_deg") ? p.number("tilt_y_deg", -10.0, 10.0) : 0.0;
    t.paper.a = std::tan(tx * kDegree);
    t.paper.b = std::tan(ty * kDegree);
    t.paper.c = z - t.paper.a * m.x() - t.paper.b * m.y();
  }
  t.light = stone(f, "light", t.light);
  t.thick = stone(f, "thick", t.thick);
  if (f.has("lag")) t.lag = true_lag(f);
  return t;
}

BrushTruth load_brush_truth(const std::filesystem::path& path, const Calibration& c) {
  return parse_brush_truth(read_text_file(path), path.string(), c);
}

std::string brush_truth_to_json(const BrushTruth& t, const Calibration& c) {
  json table = json::array();
  if (t.width_table.empty()) {
    for (double d = 0.0; d <= 30.0; d += 2.0) table.push_back({d, t.width_at(d)});
  } else {
    for (const auto& d : t.width_table) table.push_back({d.descent_mm, d.width_mm});
  }
  const auto st = [](const InkStone& s) {
    return json{{"centre", {s.centre.x(), s.centre.y()}},
                {"radius_mm", s.radius_mm},
                {"surface_z_mm", s.surface_z_mm}};
  };
  json j{{"suiboku_brush", 1},
         {"width_table", table},
         {"tip_mm", t.tip_mm},
         {"paper",
          {{"z_mm", t.paper.z(sheet_centre(c))},
           {"tilt_x_deg", std::atan(t.paper.a) / kDegree},
           {"tilt_y_deg", std::atan(t.paper.b) / kDegree}}},
         {"light", st(t.light)},
         {"thick", st(t.thick)}};
  if (!t.lag.none()) {
    json lag = json::array();
    for (const auto& [d, l] : t.lag.table) lag.push_back({d, l});
    j["lag"] = {
        {"table", lag}, {"relax_ratio", t.lag.relax_ratio}, {"droplet_tail", t.lag.droplet_tail}};
  }
  return j.dump(1) + "\n";
}

}  // namespace suiboku
