#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace sightline::core {

// The exception for bad input anywhere in sightline: a file, a field or a line
// that breaks a rule. Its message reads "where: what was wrong", for example
// "curve.json: curves[0].knots[4] = 0.5 is less than knots[3] = 1; knots must be
// non-decreasing". Readers add the file name with `in(file)`; the command line
// prints the message on one line and exits with status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

  // The same error, located inside `context` (a file name, or a field path such
  // as "curves[2]"): "context: message".
  InputError in(std::string_view context) const;
};

// A double as the shortest decimal text that reads back to the same value
// ("0.1", "3", "1e+300", "nan", "inf"), for error messages.
std::string format_number(double value);

}  // namespace sightline::core
