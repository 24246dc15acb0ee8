// Strict reading of JSON documents (projects, programs, journals): every read names the file and
// the field's path when it fails ("f.suiboku: strokes[3].thickness.t_min: missing"). For .cpp
// files only: it brings nlohmann/json along.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/base/error.hpp"

namespace suiboku {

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
    if (!std::isfinite(d) || d < lo || d > hi) {
      std::ostringstream s;
      s << "must lie in [" << lo << ", " << hi << "] (got " << d << ")";
      throw field_error(file_, where(key), s.str());
    }
    return d;
  }
  float real(const std::string& key, double lo, double hi) const {
    return static_cast<float>(number(key, lo, hi));
  }
  long long integer(const std::string& key, long long lo, long long hi) const {
    const nlohmann::json& v = get(key);
    if (!v.is_number_integer()) throw field_error(file_, where(key), "must be an integer");
    const long long i = v.get<long long>();
    if (i < lo || i > hi)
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
  Error error(const std::string& key, const std::string& message) const {
    return field_error(file_, where(key), message);
  }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& j_;
  std::string file_, path_;
};

}  // namespace suiboku
