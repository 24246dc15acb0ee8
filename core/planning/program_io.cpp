// RobotProgram ⇄ JSON ("suiboku_program": 1): what `plan` writes and `draw PROGRAM.json` reads.
#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"
#include "core/planning/robot_program.hpp"

namespace suiboku {
namespace {

using nlohmann::json;

json xyz(const Eigen::Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

Eigen::Vector3d read_xyz(const Fields& f, const std::string& key) {
  const json& a = f.array(key);
  if (a.size() != 3) throw f.error(key, "must be [x, y, z]");
  double v[3];
  for (std::size_t i = 0; i < 3; ++i) {
    if (!a[i].is_number() || !std::isfinite(a[i].get<double>()))
      throw f.error(key, "must be [x, y, z] of finite numbers");
    v[i] = a[i].get<double>();
  }
  return {v[0], v[1], v[2]};
}

}  // namespace

std::string program_to_json(const RobotProgram& p) {
  json motions = json::array();
  for (const Motion& m : p.motions)
    motions.push_back({{"kind", std::string(enum_name(m.kind))},
                       {"target", xyz(m.target)},
                       {"speed_mm_s", m.speed_mm_s},
                       {"duration_s", m.duration_s},
                       {"stroke", m.stroke_id},
                       {"action", std::string(enum_name(m.action))}});
  const ProgramSummary& s = p.summary;
  const ImageToRobot& map = p.image_map;
  json j{{"suiboku_program", 1},
         {"summary",
          {{"strokes", s.strokes},
           {"dips", s.dips},
           {"drawn_mm", s.drawn_mm},
           {"travel_mm", s.travel_mm},
           {"pen_up_travel_artist_order_mm", s.travel_artist_mm},
           {"pen_up_travel_travel_order_mm", s.travel_ordered_mm},
           {"estimated_time_s", s.time_s},
           {"scale_mm_per_px", s.scale_mm_per_px}}},
         {"image_map",
          {{"scale_mm_per_px", map.s},
           {"centroid_px", {map.centroid_px.x(), map.centroid_px.y()}},
           {"origin_mm", {map.origin_mm.x(), map.origin_mm.y()}}}},
         {"motions", motions}};
  return j.dump(1) + "\n";
}

RobotProgram parse_program(const std::string& text, const std::string& source) {
  const json doc = parse_json_document(text, source);
  const Fields f(doc, source, "");
  if (!f.has("suiboku_program"))
    throw f.error("suiboku_program",
                  "missing: not a Suiboku robot program (plan writes one from a project)");
  const long long version = f.integer("suiboku_program", 1, 1000000);
  if (version != 1)
    throw f.error("suiboku_program",
                  "version " + std::to_string(version) + " is newer than this Suiboku reads (1)");
  RobotProgram p;
  const Fields s = f.object("summary");
  p.summary.strokes = static_cast<int>(s.integer("strokes", 0, 1 << 30));
  p.summary.dips = static_cast<int>(s.integer("dips", 0, 1 << 30));
  p.summary.drawn_mm = s.number("drawn_mm", 0.0, 1e9);
  p.summary.travel_mm = s.number("travel_mm", 0.0, 1e9);
  p.summary.travel_artist_mm = s.number("pen_up_travel_artist_order_mm", 0.0, 1e9);
  p.summary.travel_ordered_mm = s.number("pen_up_travel_travel_order_mm", 0.0, 1e9);
  p.summary.time_s = s.number("estimated_time_s", 0.0, 1e9);
  p.summary.scale_mm_per_px = s.number("scale_mm_per_px", 0.0, 1e6);
  const Fields m = f.object("image_map");
  p.image_map.s = m.number("scale_mm_per_px", 1e-9, 1e6);
  const json& c = m.array("centroid_px");
  const json& o = m.array("origin_mm");
  if (c.size() != 2 || !c[0].is_number() || !c[1].is_number())
    throw m.error("centroid_px", "must be [x, y]");
  if (o.size() != 2 || !o[0].is_number() || !o[1].is_number())
    throw m.error("origin_mm", "must be [x, y]");
  p.image_map.centroid_px = {c[0].get<double>(), c[1].get<double>()};
  p.image_map.origin_mm = {o[0].get<double>(), o[1].get<double>()};
  const json& motions = f.array("motions");
  for (std::size_t i = 0; i < motions.size(); ++i) {
    const Fields mf(motions[i], source, "motions[" + std::to_string(i) + "]");
    Motion mo;
    mo.kind = mf.name<MotionKind>("kind", parse_enum<MotionKind>, enum_list<MotionKind>().c_str());
    mo.target = read_xyz(mf, "target");
    mo.speed_mm_s = mf.number("speed_mm_s", 0.0, 1000.0);
    mo.duration_s = mf.number("duration_s", 0.0, 1e6);
    mo.stroke_id = static_cast<std::uint64_t>(mf.integer("stroke", 0, 1LL << 62));
    const std::string action = mf.string("action");
    const auto known = parse_enum<MotionAction>(action);
    if (!known)
      throw mf.error("action",
                     "unknown action '" + action + "' (" + enum_list<MotionAction>() + ")");
    mo.action = *known;
    if (mo.kind != MotionKind::Dwell && mo.speed_mm_s <= 0.0)
      throw mf.error("speed_mm_s", "a move needs a speed above 0");
    p.motions.push_back(std::move(mo));
  }
  if (p.motions.empty()) throw f.error("motions", "the program has no motion");
  return p;
}

}  // namespace suiboku
