#include "scenes/json_reader.h"

#include <cmath>
#include <sstream>

namespace candela {
namespace {

std::string describe(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

[[noreturn]] void error(const std::string& file, const std::string& key_path, const std::string& expected,
                        const nlohmann::json* got) {
  std::ostringstream s;
  s << file << ": " << (key_path.empty() ? "(top level)" : key_path) << ": expected " << expected;
  if (got) s << ", got " << describe(*got);
  throw SceneError(s.str());
}

std::string range_text(const NumberRange& r) {
  std::ostringstream s;
  if (r.min > -1e300 && r.max < 1e300)
    s << " in " << (r.min_exclusive ? "(" : "[") << r.min << ", " << r.max << "]";
  else if (r.min > -1e300)
    s << (r.min_exclusive ? " > " : " >= ") << r.min;
  else if (r.max < 1e300)
    s << " <= " << r.max;
  return s.str();
}

}  // namespace

double json_number(const nlohmann::json& v, const std::string& key_path, const std::string& file, NumberRange range) {
  if (!v.is_number()) error(file, key_path, "a number" + range_text(range), &v);
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < range.min || (range.min_exclusive && x == range.min) || x > range.max)
    error(file, key_path, "a finite number" + range_text(range), &v);
  return x;
}

JsonObject::JsonObject(const nlohmann::json& value, std::string path, std::string file)
    : value_(value), path_(std::move(path)), file_(std::move(file)) {
  if (!value_.is_object()) error(file_, path_, "an object", &value_);
}

std::string JsonObject::key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void JsonObject::fail(const std::string& key, const std::string& expected) const {
  const nlohmann::json* got = value_.contains(key) ? &value_.at(key) : nullptr;
  error(file_, key.empty() ? path_ : key_path(key), expected, got);
}

const nlohmann::json& JsonObject::raw(const std::string& key) {
  read_.insert(key);
  if (!value_.contains(key)) error(file_, key_path(key), "this key (it is required)", nullptr);
  return value_.at(key);
}

std::optional<nlohmann::json> JsonObject::optional_raw(const std::string& key) {
  read_.insert(key);
  if (!value_.contains(key)) return std::nullopt;
  return value_.at(key);
}

double JsonObject::number(const std::string& key, NumberRange range) {
  return json_number(raw(key), key_path(key), file_, range);
}

double JsonObject::number_or(const std::string& key, double fallback, NumberRange range) {
  return has(key) ? number(key, range) : (read_.insert(key), fallback);
}

std::optional<double> JsonObject::optional_number(const std::string& key, NumberRange range) {
  if (!has(key)) {
    read_.insert(key);
    return std::nullopt;
  }
  return number(key, range);
}

int JsonObject::integer(const std::string& key, int min, int max) {
  const auto& v = raw(key);
  if (!v.is_number_integer() && !(v.is_number() && std::floor(v.get<double>()) == v.get<double>()))
    error(file_, key_path(key), "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]", &v);
  const double x = v.get<double>();
  if (x < min || x > max)
    error(file_, key_path(key), "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]", &v);
  return static_cast<int>(x);
}

int JsonObject::integer_or(const std::string& key, int fallback, int min, int max) {
  return has(key) ? integer(key, min, max) : (read_.insert(key), fallback);
}

bool JsonObject::boolean_or(const std::string& key, bool fallback) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  const auto& v = raw(key);
  if (!v.is_boolean()) error(file_, key_path(key), "true or false", &v);
  return v.get<bool>();
}

std::string JsonObject::string(const std::string& key) {
  const auto& v = raw(key);
  if (!v.is_string()) error(file_, key_path(key), "a string", &v);
  return v.get<std::string>();
}

std::string JsonObject::string_or(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : (read_.insert(key), fallback);
}

glm::vec3 JsonObject::vec3(const std::string& key) {
  const auto& v = raw(key);
  if (!v.is_array() || v.size() != 3) error(file_, key_path(key), "an array of 3 numbers", &v);
  glm::vec3 r;
  for (int i = 0; i < 3; ++i)
    r[i] = static_cast<float>(json_number(v[static_cast<std::size_t>(i)], key_path(key) + "[" + std::to_string(i) + "]",
                                          file_, {-3.4e38, 3.4e38}));  // what a float holds
  return r;
}

glm::vec3 JsonObject::vec3_or(const std::string& key, glm::vec3 fallback) {
  return has(key) ? vec3(key) : (read_.insert(key), fallback);
}

std::vector<double> JsonObject::numbers(const std::string& key, NumberRange range) {
  const auto& v = raw(key);
  if (!v.is_array()) error(file_, key_path(key), "an array of numbers", &v);
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(json_number(v[i], key_path(key) + "[" + std::to_string(i) + "]", file_, range));
  return out;
}

JsonObject JsonObject::object(const std::string& key) { return JsonObject(raw(key), key_path(key), file_); }

std::vector<nlohmann::json> JsonObject::array(const std::string& key) {
  const auto& v = raw(key);
  if (!v.is_array()) error(file_, key_path(key), "an array", &v);
  return std::vector<nlohmann::json>(v.begin(), v.end());
}

std::string JsonObject::one_of(const std::vector<std::string>& keys, bool required) {
  std::string found, all;
  for (const auto& k : keys) {
    all += (all.empty() ? "" : ", ") + k;
    if (has(k)) {
      if (!found.empty()) error(file_, path_, "only one of " + all + " (both " + found + " and " + k + " given)", nullptr);
      found = k;
    }
  }
  if (found.empty() && required) error(file_, path_, "one of the keys " + all, nullptr);
  return found;
}

void JsonObject::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (!read_.count(it.key())) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      error(file_, key_path(it.key()), "a known key (unknown key; this object takes: " + known + ")", nullptr);
    }
  }
}

}  // namespace candela
