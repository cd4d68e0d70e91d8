#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rescueplan {

// Bad input from a file: the message names the file, the field and the problem
// ("scenario.json: tasks[3].position: inside obstacle 2 (inflated radius 450 m)"). Commands exit 2 on it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The most characters of input text (a field path, a value, a parser's context) that a message repeats:
// a hostile file must not turn one error into pages of output.
inline constexpr std::size_t max_echoed_chars = 200;

// `text`, cut to `max` characters with a note of how much was left out.
inline std::string shortened(std::string_view text, std::size_t max = max_echoed_chars) {
  std::string s(text.substr(0, max));
  if (text.size() > max) s.append("... (").append(std::to_string(text.size() - max)).append(" more characters)");
  return s;
}

// A value from the input for a message: in double quotes, shortened.
inline std::string quote_input(std::string_view text, std::size_t max = 60) {
  std::string q(1, '"');  // appended, not "\"" + ...: GCC 12 warns (-Wrestrict) on that operator+
  q.append(shortened(text, max));
  q.push_back('"');
  return q;
}

}  // namespace rescueplan
