// The registry of core's options (core/pipeline/option_registry.hpp) against the project file:
// every registered option is stored in a project under its declared key, and the reader refuses
// a value outside its declaration there (a number above or below its range, a choice not
// offered) with a message naming the field. And every declaration holds together: its default
// within its range, its flag a flag.
#include "core/pipeline/option_registry.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "core/base/error.hpp"
#include "core/pipeline/project.hpp"
#include "tests/support/projects.hpp"
#include "tests/support/strokes.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using nlohmann::json;

namespace {

Project sample_project(const test::TempDir& dir) {
  Project p = test::project_over_triangle(dir);
  p.camera.width = p.camera.height = 512;
  p.camera.focal_px = 600.0;
  p.camera.principal_px = {256.0, 256.0};
  p.options.simplifier_threshold = 0.5f;  // stored as a number, not null
  p.strokes = test::wavy_strokes(InkStyle::Kasure, 2);
  for (const Stroke& s : p.strokes.strokes)
    p.strokes.next_id = std::max(p.strokes.next_id, s.id + 1);
  return p;
}

// Every place in the document where an object holds `key`: "options.vectorize.mu",
// "strokes.items[1].dipped_ratio", as the reader names fields.
void find_key(const json& j, const std::string& key, const std::string& path,
              std::vector<std::string>& found) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string here = path.empty() ? it.key() : path + "." + it.key();
      if (it.key() == key) found.push_back(here);
      find_key(it.value(), key, here, found);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      find_key(j[i], key, path + "[" + std::to_string(i) + "]", found);
  }
}

// The json value at a path find_key() produced.
json& at(json& j, const std::string& path) {
  json* v = &j;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') ++i;
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      v = &(*v)[std::stoul(path.substr(i + 1, close - i - 1))];
      i = close + 1;
      continue;
    }
    const std::size_t end = path.find_first_of(".[", i);
    v = &(*v)[path.substr(i, end - i)];
    i = end == std::string::npos ? path.size() : end;
  }
  return *v;
}

std::string load_error(const test::TempDir& dir, const json& j) {
  const auto file = dir.write("refused.suiboku", j.dump());
  try {
    load_project(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OptionRegistry, EveryDeclarationHoldsTogether) {
  std::set<const OptionSpec*> seen;
  for (const OptionSpec* o : core_options()) {
    EXPECT_TRUE(seen.insert(o).second) << o->key << " registered twice";
    EXPECT_FALSE(o->key.empty() && o->flag.empty()) << "an option with neither key nor flag";
    EXPECT_FALSE(o->help.empty()) << o->key;
    if (!o->flag.empty()) {
      EXPECT_EQ(o->flag.rfind("--", 0), 0u) << o->flag;
    }
    if (o->numeric() && o->default_text.empty()) {
      EXPECT_TRUE(o->range.contains(o->range.default_value)) << o->key;
    }
    if (o->numeric()) {
      EXPECT_LT(o->range.min, o->range.max) << o->key;
    }
    if (o->kind == OptionKind::Choice) {
      EXPECT_NE(o->choices.find('|'), std::string_view::npos);
    }
  }
}

TEST(OptionRegistry, TheProjectReaderRefusesEveryValueOutsideItsDeclarationNamingTheField) {
  const test::TempDir dir;
  save_project(dir.file("good.suiboku"), sample_project(dir));
  const json good = json::parse(test::read_text(dir.file("good.suiboku")));
  int refused = 0;
  for (const OptionSpec* o : core_options()) {
    if (o->key.empty()) continue;
    std::vector<std::string> paths;
    find_key(good, std::string(o->key), "", paths);
    ASSERT_FALSE(paths.empty()) << "the project stores no field '" << o->key << "'";
    if (!o->numeric() && o->kind != OptionKind::Choice) continue;  // lists: their own tests
    std::vector<json> bad;
    if (o->kind == OptionKind::Choice) {
      bad = {"not-a-choice"};
    } else {
      const double span = o->range.max - o->range.min;
      bad = {o->range.max + 0.01 * span + 1e-3, o->range.min - 0.01 * span - 1e-3};
    }
    for (const std::string& path : paths)
      for (const json& value : bad) {
        json j = good;
        at(j, path) = value;
        const std::string msg = load_error(dir, j);
        EXPECT_NE(msg.find(path), std::string::npos)
            << path << " = " << value.dump() << " was " << (msg.empty() ? "loaded" : msg);
        ++refused;
      }
    // The declaration's ends are within the reader's range, not beyond it (another field's
    // rule, such as t_min ≤ t_max, may still refuse them).
    if (o->numeric())
      for (const double end : {o->range.min, o->range.max}) {
        json j = good;
        at(j, paths.front()) = end;
        const std::string msg = load_error(dir, j);
        EXPECT_EQ(msg.find("must lie in"), std::string::npos) << msg;
      }
  }
  EXPECT_GT(refused, 30);
}
