#include "core/planning/draw_journal.hpp"

#include <nlohmann/json.hpp>

#include "core/io/json_fields.hpp"

namespace suiboku {

using nlohmann::json;

std::size_t motions_done(const DrawJournal& j, std::uint64_t executed) {
  const DrawSession& s = j.session;
  if (executed <= s.base_index || s.last_frame.empty() ||
      executed > s.base_index + s.last_frame.back() + 1)
    return j.done_motions;  // nothing of this session executed, or a device that lost count
  const std::uint64_t frames = executed - s.base_index;
  std::size_t done = j.done_motions;
  for (std::size_t i = 0; i < s.last_frame.size() && s.last_frame[i] < frames; ++i)
    if (s.origin[i] >= 0) done = std::max(done, static_cast<std::size_t>(s.origin[i]) + 1);
  return done;
}

std::string journal_to_json(const DrawJournal& j) {
  json program = json::parse(program_to_json(j.program));
  json doc{{"suiboku_journal", 1},
           {"program_sha256", j.program_sha256},
           {"done_motions", j.done_motions},
           {"finished_strokes", j.finished_strokes},
           {"strokes", j.strokes},
           {"complete", j.complete},
           {"session",
            {{"base_index", j.session.base_index},
             {"capacity", j.session.capacity},
             {"device_time_ms", j.session.device_time_ms},
             {"origin", j.session.origin},
             {"last_frame", j.session.last_frame}}},
           {"program", program}};
  return doc.dump() + "\n";
}

DrawJournal parse_journal(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(source + ": not JSON (" + e.what() + ")");
  }
  const Fields f(doc, source, "");
  if (f.integer("suiboku_journal", 1, 1000000) != 1)
    throw f.error("suiboku_journal", "is a newer journal than this Suiboku reads (1)");
  DrawJournal j;
  j.program = parse_program(f.get("program").dump(), source + ": program");
  j.program_sha256 = f.string("program_sha256");
  j.done_motions = static_cast<std::size_t>(
      f.integer("done_motions", 0, static_cast<long long>(j.program.motions.size())));
  j.finished_strokes = static_cast<int>(f.integer("finished_strokes", 0, 1 << 30));
  j.strokes = static_cast<int>(f.integer("strokes", 0, 1 << 30));
  j.complete = f.boolean("complete");
  const Fields s = f.object("session");
  j.session.base_index = static_cast<std::uint64_t>(s.integer("base_index", 0, 1LL << 62));
  j.session.capacity = static_cast<std::size_t>(s.integer("capacity", 1, 1024));
  // Journals written before the device's clock was recorded: 0, no restart check.
  if (s.has("device_time_ms"))
    j.session.device_time_ms =
        static_cast<std::uint32_t>(s.integer("device_time_ms", 0, 0xFFFFFFFFLL));
  const json& origin = s.array("origin");
  const json& last = s.array("last_frame");
  if (origin.size() != last.size())
    throw s.error("last_frame", "must have one entry per motion of origin");
  const long n = static_cast<long>(j.program.motions.size());
  for (std::size_t i = 0; i < origin.size(); ++i) {
    if (!origin[i].is_number_integer() || origin[i].get<long>() < -1 || origin[i].get<long>() >= n)
      throw s.error("origin", "entries must be motion numbers of the program, or -1");
    if (!last[i].is_number_unsigned() ||
        (i > 0 && last[i].get<std::uint64_t>() <= j.session.last_frame.back()))
      throw s.error("last_frame", "entries must be increasing frame numbers");
    j.session.origin.push_back(origin[i].get<long>());
    j.session.last_frame.push_back(last[i].get<std::uint64_t>());
  }
  return j;
}

}  // namespace suiboku
