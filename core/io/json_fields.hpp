// Strict reading of JSON documents (projects, programs, journals): every read names the file and
// the field's path when it fails ("f.suiboku: strokes[3].thickness.t_min: missing"). For .cpp
// files only: it brings nlohmann/json along.
//
// Inputs   JSON text and the file's name (for messages); Fields: a parsed object, that name and
//          its path; each read: a key with its range [lo, hi], or an OptionSpec
// Outputs  the nlohmann::json document; reads return double, float, long long, bool, string, a
//          nested Fields, the array or the parsed name, as stored (no default, no clamping)
// Errors   Error "FILE[: FIELD]: why" from parse_json_document, the constructor and every read:
//          not valid JSON, not an object, missing, of the wrong type, out of range, not allowed
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/base/option_spec.hpp"

namespace suiboku {

namespace json_detail {

// Follows the path of keys and indices while nlohmann parses, so that a parse error (a number out
// of double's range such as 1e999, a syntax error) names the field it happened in.
class PathSax : public nlohmann::json_sax<nlohmann::json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    stack_.back().key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }
  // "strokes.items[3].shape[7]" for the value being read when the parse failed.
  std::string path() const {
    std::ostringstream out;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      if (f.array)
        out << '[' << f.index + (i + 1 == stack_.size() ? 1 : 0) << ']';
      else if (!f.key.empty())
        out << (i == 0 ? "" : ".") << f.key;
    }
    return out.str();
  }

 private:
  struct Frame {
    bool array = false;
    long long index = -1;
    std::string key;
  };
  bool value() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
    return true;
  }
  bool open(bool array) {
    value();
    stack_.push_back({array, -1, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  std::vector<Frame> stack_;
};

}  // namespace json_detail

// Parses a whole JSON document; any failure is an Error naming the file, the field where it
// happened and, in nlohmann's words without its exception tag, what went wrong.
inline nlohmann::json parse_json_document(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    json_detail::PathSax sax;
    nlohmann::json::sax_parse(text, &sax);
    std::string why = e.what();
    if (const auto tag = why.find("] "); why.rfind("[json.exception", 0) == 0 && tag != why.npos)
      why = why.substr(tag + 2);
    const std::string field = sax.path();
    if (field.empty()) throw file_error(file, "not valid JSON: " + why);
    throw field_error(file, field, "not valid JSON: " + why);
  }
}

// Strict field access: every read names the file and the field's path when it fails.
class Fields {
 public:
  Fields(const nlohmann::json& j, std::string file, std::string path)
      : j_(j), file_(std::move(file)), path_(std::move(path)) {
    if (!j_.is_object())
      throw field_error(file_, path_.empty() ? "(document)" : path_, "must be an object");
  }
  std::string where(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  const nlohmann::json& get(const std::string& key) const {
    const auto it = j_.find(key);
    if (it == j_.end()) throw field_error(file_, where(key), "missing");
    return *it;
  }
  bool has(const std::string& key) const { return j_.contains(key); }
  double number(const std::string& key, double lo, double hi) const {
    const nlohmann::json& v = get(key);
    if (!v.is_number()) throw field_error(file_, where(key), "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) throw range_error(key, lo, hi, d);
    return d;
  }
  float real(const std::string& key, double lo, double hi) const {
    return static_cast<float>(number(key, lo, hi));
  }
  // The option's field (its key), held to its declared range (core/base/option_spec.hpp). The
  // value is kept as a float, so the range is compared at float precision: a λ of 1/12 written
  // as a float is within [1/12, 7/12].
  float real(const OptionSpec& option) const {
    const std::string key(option.key);
    const nlohmann::json& v = get(key);
    if (!v.is_number()) throw field_error(file_, where(key), "must be a number");
    const double d = v.get<double>();
    const auto f = static_cast<float>(d);
    if (!(std::isfinite(d) && f >= static_cast<float>(option.range.min) &&
          f <= static_cast<float>(option.range.max)))
      throw range_error(key, option.range.min, option.range.max, d);
    return f;
  }
  // An Integer option's field, held to its declared range.
  long long integer(const OptionSpec& option) const {
    return integer(std::string(option.key), std::llround(option.range.min),
                   std::llround(option.range.max));
  }
  long long integer(const std::string& key, long long lo, long long hi) const {
    const nlohmann::json& v = get(key);
    if (!v.is_number_integer()) throw field_error(file_, where(key), "must be an integer");
    const bool too_big = v.is_number_unsigned() && v.get<unsigned long long>() > 1ull << 62;
    const long long i = too_big ? hi : v.get<long long>();
    if (too_big || i < lo || i > hi)
      throw field_error(file_, where(key),
                        "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return i;
  }
  bool boolean(const std::string& key) const {
    const nlohmann::json& v = get(key);
    if (!v.is_boolean()) throw field_error(file_, where(key), "must be true or false");
    return v.get<bool>();
  }
  std::string string(const std::string& key) const {
    const nlohmann::json& v = get(key);
    if (!v.is_string()) throw field_error(file_, where(key), "must be a string");
    return v.get<std::string>();
  }
  Fields object(const std::string& key) const { return Fields(get(key), file_, where(key)); }
  const nlohmann::json& array(const std::string& key) const {
    const nlohmann::json& v = get(key);
    if (!v.is_array()) throw field_error(file_, where(key), "must be an array");
    return v;
  }
  template <typename T, typename Parse>
  T name(const std::string& key, Parse parse, const char* allowed) const {
    const auto v = parse(string(key));
    if (!v) throw field_error(file_, where(key), std::string("must be one of ") + allowed);
    return *v;
  }
  // A Choice option's field: one of its declared values, parsed by `parse`.
  template <typename T, typename Parse>
  T name(const OptionSpec& option, Parse parse) const {
    return name<T>(std::string(option.key), parse, choice_list(option).c_str());
  }
  Error range_error(const std::string& key, double lo, double hi, double got) const {
    std::ostringstream s;
    s << "must lie in [" << lo << ", " << hi << "] (got " << got << ")";
    return field_error(file_, where(key), s.str());
  }
  Error error(const std::string& key, const std::string& message) const {
    return field_error(file_, where(key), message);
  }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& j_;
  std::string file_, path_;
};

}  // namespace suiboku
