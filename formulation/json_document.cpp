#include "formulation/json_document.h"

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <optional>

#include "formulation/input_error.h"

namespace rescueplan::json_fields {
namespace {

using nlohmann::json;

// Follows the JSON path of the value being read (to name the field where parsing stopped), the keys seen in
// each open object (to refuse duplicates) and, while inside objects the format defines, the keys allowed.
class DocumentChecker {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  explicit DocumentChecker(const KnownFields* known) : known_(known) {}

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
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      duplicate_ = path_to(k);
      return false;
    }
    f.key = k;
    if (f.allowed && !f.allowed->contains(k)) {
      if (unknown_.size() < max_reported_unknown_fields)
        unknown_.push_back(path_to(k));
      else
        ++unknown_left_out_;
    }
    return true;
  }
  bool end_object() { return pop(); }
  bool end_array() { return pop(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    syntax_error_ = e.what();
    return false;
  }

  // The path of the value being read: "tasks[1].demand".
  std::string path() const { return path_to(std::nullopt); }

  const std::optional<std::string>& duplicate() const { return duplicate_; }
  const std::optional<std::string>& syntax_error() const { return syntax_error_; }
  std::vector<std::string> unknown_fields() const {
    std::vector<std::string> fields = unknown_;
    if (unknown_left_out_ > 0) fields.push_back("(and " + std::to_string(unknown_left_out_) + " more)");
    return fields;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t next = 0;                      // arrays: index of the element being read
    std::string key;                           // objects: key of the member being read
    std::set<std::string> keys;                // objects: keys seen so far
    std::optional<std::string> pattern;        // the path without indices, while the format defines it
    const std::set<std::string>* allowed = nullptr;  // objects the format defines: their keys
  };

  std::string path_to(const std::optional<std::string>& last_key) const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.array) {
        p += "[" + std::to_string(f.next) + "]";
        continue;
      }
      const bool innermost = i + 1 == frames_.size();
      const std::string& k = innermost && last_key ? *last_key : f.key;
      if (k.empty()) break;
      p += (p.empty() ? "" : ".") + k;
    }
    return p;
  }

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
    Frame child;
    child.array = array;
    // The format's objects are a few levels deep; past them (or inside an object it does not define) the
    // pattern is dropped, so that a deeply nested document costs nothing per level.
    constexpr std::size_t deepest_pattern = 8;
    if (known_ && frames_.size() < deepest_pattern) {
      if (frames_.empty()) {
        child.pattern = "";
      } else if (const Frame& parent = frames_.back(); parent.pattern) {
        child.pattern = parent.array ? *parent.pattern + "[]"
                                     : (parent.pattern->empty() ? parent.key : *parent.pattern + "." + parent.key);
      }
      if (!array && child.pattern) {
        const auto it = known_->objects.find(*child.pattern);
        if (it != known_->objects.end())
          child.allowed = &it->second;
        else
          child.pattern.reset();
      }
    }
    frames_.push_back(std::move(child));
    return true;
  }

  bool pop() {
    frames_.pop_back();
    return value_done();
  }

  const KnownFields* known_;
  std::vector<Frame> frames_;
  std::optional<std::string> duplicate_;
  std::optional<std::string> syntax_error_;
  std::vector<std::string> unknown_;
  std::size_t unknown_left_out_ = 0;
};

std::string field_prefix(const std::string& field) { return field.empty() ? "" : shortened(field) + ": "; }

}  // namespace

json parse_document(const std::string& text, const std::string& source, const KnownFields* known,
                    std::vector<std::string>* unknown_fields) {
  DocumentChecker checker(known);
  const bool ok = json::sax_parse(text, &checker);
  if (checker.duplicate())
    throw InputError(source + ": " + field_prefix(*checker.duplicate()) +
                     "duplicate key: an object names this field twice");
  if (!ok || checker.syntax_error())
    throw InputError(source + ": " + field_prefix(checker.path()) + "malformed JSON: " +
                     shortened(checker.syntax_error().value_or("parse failed")));
  if (unknown_fields) *unknown_fields = checker.unknown_fields();
  return json::parse(text);
}

namespace {

void check_finite(const nlohmann::ordered_json& j, const std::string& path, const std::string& what) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::logic_error(what + " to write: " + (path.empty() ? "(top level)" : path) + " is " +
                           std::to_string(j.get<double>()) + ", not a finite number; nothing was written");
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) check_finite(it.value(), path.empty() ? it.key() : path + "." + it.key(), what);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) check_finite(j[i], path + "[" + std::to_string(i) + "]", what);
}

}  // namespace

void require_finite_numbers(const nlohmann::ordered_json& document, const std::string& what) {
  check_finite(document, "", what);
}

json parse_text(const std::string& text, const std::string& source, const KnownFields* known) {
  std::vector<std::string> unknown;
  json document = parse_document(text, source, known, &unknown);
  for (const std::string& field : unknown) std::cerr << "warning: " << source << ": " << field << ": unknown field, ignored\n";
  return document;
}

}  // namespace rescueplan::json_fields
