#include "core/input_error.h"

#include <charconv>
#include <cmath>

namespace sightline::core {

InputError InputError::in(std::string_view context) const {
  return InputError(std::string(context) + ": " + what());
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)error;
  return std::string(buffer, end);
}

}  // namespace sightline::core
