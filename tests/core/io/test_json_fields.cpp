#include "core/io/json_fields.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

using namespace suiboku;
using nlohmann::json;

namespace {

std::string failure(const std::function<void()>& read) {
  try {
    read();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(JsonFields, ReadsTypedFieldsWithinRange) {
  const json j = json::parse(R"({"a": 2.5, "n": 3, "b": true, "s": "x", "o": {"k": 1}, "l": []})");
  const Fields f(j, "f.json", "");
  EXPECT_EQ(f.number("a", 0, 10), 2.5);
  EXPECT_EQ(f.real("a", 0, 10), 2.5f);
  EXPECT_EQ(f.integer("n", 0, 5), 3);
  EXPECT_TRUE(f.boolean("b"));
  EXPECT_EQ(f.string("s"), "x");
  EXPECT_EQ(f.object("o").integer("k", 0, 1), 1);
  EXPECT_TRUE(f.array("l").empty());
  EXPECT_TRUE(f.has("a"));
  EXPECT_FALSE(f.has("z"));
}

TEST(JsonFields, EveryFailureNamesTheFileAndTheFieldsPath) {
  const json j = json::parse(R"({"a": 12, "n": 1.5, "s": 3, "o": {"k": "v"}})");
  const Fields f(j, "f.json", "");
  EXPECT_EQ(failure([&] { f.number("a", 0, 10); }), "f.json: a: must lie in [0, 10] (got 12)");
  EXPECT_EQ(failure([&] { f.integer("n", 0, 5); }), "f.json: n: must be an integer");
  EXPECT_EQ(failure([&] { f.string("s"); }), "f.json: s: must be a string");
  EXPECT_EQ(failure([&] { f.number("missing", 0, 1); }), "f.json: missing: missing");
  EXPECT_EQ(failure([&] { f.object("o").integer("k", 0, 1); }), "f.json: o.k: must be an integer");
  EXPECT_EQ(failure([&] { f.object("a"); }), "f.json: a: must be an object");
  EXPECT_EQ(failure([&] { Fields(json::array(), "g.json", ""); }),
            "g.json: (document): must be an object");
}
