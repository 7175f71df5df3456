#pragma once
// Strict, typed reading of one JSON object of a scene file. Every accessor
// records the key it read; finish() rejects keys nobody read, so that a typo
// is an error naming its key path instead of a silently ignored setting.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scenes/scene_error.h"

namespace candela {

struct NumberRange {
  double min = -1e300, max = 1e300;
  bool min_exclusive = false;
  static NumberRange positive() { return {0.0, 1e300, true}; }
  static NumberRange non_negative() { return {0.0, 1e300, false}; }
  static NumberRange unit() { return {0.0, 1.0, false}; }
};

class JsonObject {
 public:
  // Throws SceneError unless value is an object.
  JsonObject(const nlohmann::json& value, std::string path, std::string file);

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const;
  bool has(const std::string& key) const { return value_.contains(key); }

  const nlohmann::json& raw(const std::string& key);  // marks key as read; throws if absent
  std::optional<nlohmann::json> optional_raw(const std::string& key);

  double number(const std::string& key, NumberRange range = {});
  double number_or(const std::string& key, double fallback, NumberRange range = {});
  std::optional<double> optional_number(const std::string& key, NumberRange range = {});
  int integer(const std::string& key, int min, int max);
  int integer_or(const std::string& key, int fallback, int min, int max);
  bool boolean_or(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  glm::vec3 vec3(const std::string& key);
  glm::vec3 vec3_or(const std::string& key, glm::vec3 fallback);
  std::vector<double> numbers(const std::string& key, NumberRange range = {});
  JsonObject object(const std::string& key);
  std::vector<nlohmann::json> array(const std::string& key);

  // Exactly one of the keys must be present; returns it (or "" when none and !required).
  std::string one_of(const std::vector<std::string>& keys, bool required);

  // Throws SceneError naming the first key that was never read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

 private:
  const nlohmann::json& value_;
  std::string path_, file_;
  mutable std::set<std::string> read_;
};

// The value of a key as a number or a SceneError naming it.
double json_number(const nlohmann::json& v, const std::string& key_path, const std::string& file, NumberRange range);

}  // namespace candela
