#pragma once
// The one strict JSON parser behind the scenario and plan readers: a key twice in one object is refused
// (plain parsers keep the last, so `"radius": -5, "radius": 400` would pass unseen), fields the format does
// not define are reported, and every message stays short whatever the text.

#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rescueplan::json_fields {

// The keys each object of a format may have, by the object's path with array indices left out: "" the top
// level, "tasks[]" every task, "summary" the summary. Objects not listed (a plan's free-form "method") are
// not checked, nor is anything inside them.
struct KnownFields {
  std::map<std::string, std::set<std::string>> objects;
};

// Parses `text`. Throws InputError "<source>: <field>: ..." on a syntax error, a number too large for a
// double ("malformed JSON: ...", naming the field where parsing stopped) or a duplicate key. When `known`
// is given, the JSON path of each field it does not list ("tasks[3].dead_line") is appended to
// `unknown_fields` (at most `max_reported_unknown_fields` of them, then one summary entry).
nlohmann::json parse_document(const std::string& text, const std::string& source, const KnownFields* known = nullptr,
                              std::vector<std::string>* unknown_fields = nullptr);

inline constexpr std::size_t max_reported_unknown_fields = 20;

// parse_document for the readers: each unknown field becomes one line on stderr,
// "warning: <source>: tasks[3].dead_line: unknown field, ignored".
nlohmann::json parse_text(const std::string& text, const std::string& source, const KnownFields* known = nullptr);

// Throws std::logic_error (an internal error: commands exit 3) naming the JSON path of the first number in
// `document` that is not finite, which JSON cannot hold (nlohmann would write null). `what` names the
// document in the message ("plan").
void require_finite_numbers(const nlohmann::ordered_json& document, const std::string& what);

}  // namespace rescueplan::json_fields
