#pragma once

#include <stdexcept>
#include <string>

namespace rescueplan {

// Bad input from a file: the message names the file, the field and the problem
// ("scenario.json: tasks[3].position: inside obstacle 2 (inflated radius 450 m)"). Commands exit 2 on it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rescueplan
