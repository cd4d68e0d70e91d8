#pragma once
// Strict readers of JSON fields that name the JSON path of whatever is wrong. Shared by the scenario and
// plan readers; throws InvalidInstance(field, problem), which the file reader prefixes with the file name.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "formulation/input_error.h"
#include "formulation/instance.h"
#include "formulation/json_document.h"

namespace rescueplan::json_fields {

using nlohmann::json;

inline std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
inline std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

inline const char* type_name(const json& j) { return j.type_name(); }

inline void require_object(const json& j, const std::string& path) {
  if (!j.is_object())
    throw InvalidInstance(path.empty() ? "(top level)" : path, std::string("expected an object, got ") + type_name(j));
}

// The member `key` of object `obj`, or nullptr when absent (null counts as absent).
inline const json* member(const json& obj, const std::string& key) {
  auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return nullptr;
  return &*it;
}

inline const json& required(const json& obj, const std::string& path, const std::string& key) {
  const json* m = member(obj, key);
  if (!m) throw InvalidInstance(join(path, key), "required field is missing");
  return *m;
}

inline double as_number(const json& j, const std::string& field) {
  if (!j.is_number()) throw InvalidInstance(field, std::string("expected a number, got ") + type_name(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InvalidInstance(field, "must be a finite number");
  return v;
}

inline double number(const json& obj, const std::string& path, const std::string& key) {
  return as_number(required(obj, path, key), join(path, key));
}

inline double number_or(const json& obj, const std::string& path, const std::string& key, double fallback) {
  const json* m = member(obj, key);
  return m ? as_number(*m, join(path, key)) : fallback;
}

inline std::optional<double> optional_number(const json& obj, const std::string& path, const std::string& key) {
  const json* m = member(obj, key);
  if (!m) return std::nullopt;
  return as_number(*m, join(path, key));
}

inline long long integer(const json& obj, const std::string& path, const std::string& key) {
  const json& j = required(obj, path, key);
  if (!j.is_number_integer())
    throw InvalidInstance(join(path, key), std::string("expected an integer, got ") +
                                               (j.is_number() ? j.dump() : std::string(type_name(j))));
  return j.get<long long>();
}

inline std::string as_string(const json& j, const std::string& field) {
  if (!j.is_string()) throw InvalidInstance(field, std::string("expected a string, got ") + type_name(j));
  return j.get<std::string>();
}

inline std::string string(const json& obj, const std::string& path, const std::string& key) {
  return as_string(required(obj, path, key), join(path, key));
}

inline const json& array(const json& obj, const std::string& path, const std::string& key) {
  const json& j = required(obj, path, key);
  if (!j.is_array()) throw InvalidInstance(join(path, key), std::string("expected an array, got ") + type_name(j));
  return j;
}

inline Point as_point(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 2) throw InvalidInstance(field, "expected a point [x, y]");
  return {as_number(j[0], field + "[0]"), as_number(j[1], field + "[1]")};
}

inline Point point(const json& obj, const std::string& path, const std::string& key) {
  return as_point(required(obj, path, key), join(path, key));
}

}  // namespace rescueplan::json_fields
