#include "core/robot/calibration.hpp"

#include <Eigen/Dense>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/error.hpp"
#include "core/io/json_fields.hpp"
#include "core/io/text_file.hpp"
#include "core/robot/kinematics.hpp"

namespace suiboku {
namespace {

using nlohmann::json;

double number(const json& j, const std::string& key, const std::string& src, double lo, double hi) {
  if (!j.contains(key)) throw field_error(src, key, "missing");
  if (!j[key].is_number()) throw field_error(src, key, "must be a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << "must lie in [" << lo << ", " << hi << "] (got " << v << ")";
    throw field_error(src, key, s.str());
  }
  return v;
}

std::vector<double> numbers(const json& j, const std::string& key, const std::string& src,
                            std::size_t n) {
  if (!j.contains(key)) throw field_error(src, key, "missing");
  const json& a = j[key];
  if (!a.is_array() || a.size() != n)
    throw field_error(src, key, "must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const json& v : a) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw field_error(src, key, "must be an array of " + std::to_string(n) + " numbers");
    out.push_back(v.get<double>());
  }
  return out;
}

InkStone stone(const json& j, const std::string& key, const std::string& src) {
  if (!j.contains(key) || !j[key].is_object()) throw field_error(src, key, "must be an object");
  const json& s = j[key];
  const auto c = numbers(s, "centre", src + ": " + key, 2);
  return {{c[0], c[1]},
          number(s, "radius_mm", src + ": " + key, 1.0, 200.0),
          number(s, "surface_z_mm", src + ": " + key, -300.0, 300.0)};
}

BrushLag brush_lag(const json& j, const std::string& key, const std::string& src) {
  if (!j[key].is_object()) throw field_error(src, key, "must be an object");
  const json& l = j[key];
  const std::string where = src + ": " + key;
  BrushLag lag;
  if (l.contains("table")) {  // measured lags, in place of the line
    if (!l["table"].is_array() || l["table"].size() < 2)
      throw field_error(src, key + ".table", "must be at least two [descent_mm, lag_mm] pairs");
    for (std::size_t i = 0; i < l["table"].size(); ++i) {
      const json& e = l["table"][i];
      const std::string entry = key + ".table[" + std::to_string(i) + "]";
      if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number())
        throw field_error(src, entry, "must be [descent_mm, lag_mm]");
      const double d = e[0].get<double>(), ell = e[1].get<double>();
      if (!(d >= 0.0 && d <= 60.0 && ell >= 0.0 && ell <= 30.0))
        throw field_error(src, entry, "descent must lie in [0, 60] mm and the lag in [0, 30] mm");
      if (!lag.table.empty() && !(d > lag.table.back().first))
        throw field_error(src, entry, "descents must increase");
      lag.table.emplace_back(d, ell);
    }
  } else {
    lag.lag_mm = number(l, "lag_mm", where, -20.0, 20.0);
    lag.lag_per_mm = number(l, "lag_per_mm", where, -2.0, 2.0);
  }
  lag.relax_ratio = number(l, "relax_ratio", where, 0.05, 20.0);
  if (l.contains("pivot_deg")) lag.pivot_deg = number(l, "pivot_deg", where, 5.0, 180.0);
  return lag;
}

// The arm must reach every ink stone (its centre at the safe height and at the deepest dip) and
// every paper corner: a calibration that places them out of reach is named here, by its field,
// rather than later by the first motion that goes there.
void check_reachable(const Calibration& c, const std::string& src) {
  const auto reach = [&](const std::string& field, const Eigen::Vector3d& p) {
    const IkResult ik = inverse_kinematics(p, c.arm, c.limits);
    if (!ik.joints) {
      std::ostringstream s;
      s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") is out of the arm's reach ("
        << ik.problem << ")";
      throw field_error(src, field, s.str());
    }
  };
  for (const auto& [field, stone] : {std::pair{"light_ink", c.light}, {"thick_ink", c.thick}}) {
    const Eigen::Vector2d at = stone.centre;
    reach(std::string(field) + ".centre", {at.x(), at.y(), stone.surface_z_mm + c.safe_height_mm});
    reach(std::string(field) + ".surface_z_mm",
          {at.x(), at.y(), stone.surface_z_mm - c.brush_length_mm * 7.0 / 12.0});
  }
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  for (const double x : {c.paper.x_min, c.paper.x_max})
    for (const double y : {c.paper.y_min, c.paper.y_max})
      reach("paper_rect", {x, y, plane.z({x, y})});
}

// A table of [descent_mm, width_mm] pairs, both columns increasing.
std::vector<DescentSample> descent_pairs(const json& j, const std::string& key,
                                         const std::string& src) {
  if (!j.contains(key) || !j[key].is_array())
    throw field_error(src, key, "must be an array of [descent_mm, width_mm]");
  std::vector<DescentSample> t;
  for (const json& p : j[key]) {
    const std::string entry = key + "[" + std::to_string(t.size()) + "]";
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
        !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
      throw field_error(src, entry, "must be [descent_mm, width_mm]");
    const DescentSample d{p[0].get<double>(), p[1].get<double>()};
    if (!t.empty() && !(d.descent_mm > t.back().descent_mm && d.width_mm > t.back().width_mm))
      throw field_error(src, entry,
                        "descent and width must both increase from the entry before (a deeper "
                        "brush paints wider)");
    t.push_back(d);
  }
  return t;
}

}  // namespace

WidthLaw width_law(const Calibration& c) {
  return {fit_descent(c.descent_table), c.monotone_table, c.max_descent_mm};
}

PaperPlane fit_paper_plane(const std::vector<Eigen::Vector3d>& probes) {
  if (probes.size() < 3) throw Error("the paper plane needs at least three probed points");
  Eigen::MatrixXd a(static_cast<Eigen::Index>(probes.size()), 3);
  Eigen::VectorXd z(static_cast<Eigen::Index>(probes.size()));
  for (std::size_t i = 0; i < probes.size(); ++i) {
    a.row(static_cast<Eigen::Index>(i)) << probes[i].x(), probes[i].y(), 1.0;
    z(static_cast<Eigen::Index>(i)) = probes[i].z();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 3) throw Error("the probed paper points lie on one line: probe three corners");
  const Eigen::Vector3d p = qr.solve(z);
  return {p(0), p(1), p(2)};
}

Calibration parse_calibration(const std::string& text, const std::string& src) {
  const json j = parse_json_document(text, src);
  if (!j.is_object()) throw file_error(src, "must be a JSON object");
  if (!j.contains("suiboku_calibration") || !j["suiboku_calibration"].is_number_integer() ||
      j["suiboku_calibration"].get<int>() != 1)
    throw field_error(src, "suiboku_calibration",
                      "must be 1 (the only version this Suiboku reads)");
  Calibration c;
  c.descent_table = descent_pairs(j, "descent_table", src);
  try {
    fit_descent(c.descent_table);
  } catch (const Error& e) {
    throw field_error(src, "descent_table", e.what());
  }
  c.monotone_table.clear();
  if (j.contains("monotone_table")) {
    c.monotone_table = descent_pairs(j, "monotone_table", src);
    if (c.monotone_table.size() < 2)
      throw field_error(src, "monotone_table", "needs at least two [descent_mm, width_mm] pairs");
  }
  if (!j.contains("paper_probes") || !j["paper_probes"].is_array())
    throw field_error(src, "paper_probes", "must be an array of [x, y, z]");
  c.paper_probes.clear();
  for (const json& p : j["paper_probes"]) {
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
        !p[2].is_number())
      throw field_error(src, "paper_probes[" + std::to_string(c.paper_probes.size()) + "]",
                        "must be [x, y, z]");
    c.paper_probes.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  }
  try {
    fit_paper_plane(c.paper_probes);
  } catch (const Error& e) {
    throw field_error(src, "paper_probes", e.what());
  }
  const auto rect = numbers(j, "paper_rect", src, 4);
  c.paper = {rect[0], rect[1], rect[2], rect[3]};
  if (!(c.paper.x_min < c.paper.x_max && c.paper.y_min < c.paper.y_max))
    throw field_error(src, "paper_rect", "must be [x_min, x_max, y_min, y_max] with min < max");
  const auto tool = numbers(j, "tool_offset", src, 2);
  c.arm.tool_x_mm = tool[0];
  c.arm.tool_z_mm = tool[1];
  c.light = stone(j, "light_ink", src);
  c.thick = stone(j, "thick_ink", src);
  c.safe_height_mm = number(j, "safe_height_mm", src, 2.0, 150.0);
  c.brush_length_mm = number(j, "brush_length_mm", src, 5.0, 200.0);
  c.max_descent_mm = number(j, "max_descent_mm", src, 0.0, 60.0);
  c.drawing_speed_mm_s = number(j, "drawing_speed_mm_s", src, 50.0, 120.0);
  c.travel_speed_mm_s = number(j, "travel_speed_mm_s", src, 10.0, 300.0);
  c.acceleration_mm_s2 = number(j, "acceleration_mm_s2", src, 10.0, 2000.0);
  c.margin_mm = number(j, "margin_mm", src, 0.0, 100.0);
  if (j.contains("brush_lag")) c.lag = brush_lag(j, "brush_lag", src);
  check_reachable(c, src);
  return c;
}

Calibration load_calibration(const std::filesystem::path& path) {
  return parse_calibration(read_text_file(path), path.string());
}

std::string calibration_to_json(const Calibration& c) {
  json table = json::array(), probes = json::array();
  for (const auto& d : c.descent_table) table.push_back({d.descent_mm, d.width_mm});
  for (const auto& p : c.paper_probes) probes.push_back({p.x(), p.y(), p.z()});
  const auto st = [](const InkStone& s) {
    return json{{"centre", {s.centre.x(), s.centre.y()}},
                {"radius_mm", s.radius_mm},
                {"surface_z_mm", s.surface_z_mm}};
  };
  json j{{"suiboku_calibration", 1},
         {"descent_table", table},
         {"paper_probes", probes},
         {"paper_rect", {c.paper.x_min, c.paper.x_max, c.paper.y_min, c.paper.y_max}},
         {"tool_offset", {c.arm.tool_x_mm, c.arm.tool_z_mm}},
         {"light_ink", st(c.light)},
         {"thick_ink", st(c.thick)},
         {"safe_height_mm", c.safe_height_mm},
         {"brush_length_mm", c.brush_length_mm},
         {"max_descent_mm", c.max_descent_mm},
         {"drawing_speed_mm_s", c.drawing_speed_mm_s},
         {"travel_speed_mm_s", c.travel_speed_mm_s},
         {"acceleration_mm_s2", c.acceleration_mm_s2},
         {"margin_mm", c.margin_mm}};
  if (!c.monotone_table.empty()) {
    json monotone = json::array();
    for (const auto& d : c.monotone_table) monotone.push_back({d.descent_mm, d.width_mm});
    j["monotone_table"] = monotone;
  }
  if (!c.lag.none()) {
    json lag = {{"relax_ratio", c.lag.relax_ratio}, {"pivot_deg", c.lag.pivot_deg}};
    if (c.lag.table.empty()) {
      lag["lag_mm"] = c.lag.lag_mm;
      lag["lag_per_mm"] = c.lag.lag_per_mm;
    } else {
      json table = json::array();
      for (const auto& [d, ell] : c.lag.table) table.push_back({d, ell});
      lag["table"] = table;
    }
    j["brush_lag"] = lag;
  }
  return j.dump(1) + "\n";
}

}  // namespace suiboku
