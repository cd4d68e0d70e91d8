#pragma once
// Strict readers of JSON fields that name the JSON path of whatever is wrong. Shared by the scenario and
// plan readers; throws InvalidInstance(field, problem), which the file reader prefixes with the file name.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "formulation/input_error.h"
#include "formulation/instance.h"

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

// A SAX handler that only follows the JSON path of the value being read, so that a parse failure can name
// the field where it stopped ("tasks[0].demand" for a 1e999 there).
class PathTracker {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  bool null() { return value_done(); }
  bool boolean(bool) { return value_done(); }
  bool number_integer(number_integer_t) { return value_done(); }
  bool number_unsigned(number_unsigned_t) { return value_done(); }
  bool number_float(number_float_t, const string_t&) { return value_done(); }
  bool string(string_t&) { return value_done(); }
  bool binary(binary_t&) { return value_done(); }
  bool start_object(std::size_t) { return push(false); }
  bool start_array(std::size_t) { return push(true); }
  bool key(string_t& k) {
    frames_.back().key = k;
    return true;
  }
  bool end_object() { return pop(); }
  bool end_array() { return pop(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array) {
        p = index(p, f.next);
      } else {
        if (f.key.empty()) break;
        p = join(p, f.key);
      }
    }
    return p;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t next = 0;  // arrays: index of the element being read
    std::string key;       // objects: key of the member being read, empty between members
  };
  bool value_done() {
    if (!frames_.empty()) {
      if (frames_.back().array)
        ++frames_.back().next;
      else
        frames_.back().key.clear();
    }
    return true;
  }
  bool push(bool array) {
    frames_.push_back({array, 0, {}});
    return true;
  }
  bool pop() {
    frames_.pop_back();
    return value_done();
  }
  std::vector<Frame> frames_;
};

// Parses JSON text; on any failure (syntax, or a number too large for a double) throws InputError
// "<source>: <field>: malformed JSON: ..." naming the field where parsing stopped, when inside one.
inline json parse_text(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    PathTracker tracker;
    json::sax_parse(text, &tracker);
    const std::string field = tracker.path();
    throw InputError(source + ": " + (field.empty() ? "" : field + ": ") + "malformed JSON: " + e.what());
  }
}

}  // namespace rescueplan::json_fields
