#include "apps/option_values.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "curves/input_error.h"

namespace sightline::apps {

namespace {

using curves::InputError;

// A whole number or a decimal that fills the text exactly.
template <class T>
bool parse_exact(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && ptr == end;
}

}  // namespace

glm::dvec3 parse_vec3(const std::string& text, const std::string& option) {
  glm::dvec3 v(0.0);
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos) ||
        !parse_exact(
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start),
            v[i]) ||
        !std::isfinite(v[i]))
      throw InputError(option + " " + text +
                       ": expected three finite numbers separated by commas, such as 1,2.5,-3");
    start = comma + 1;
  }
  return v;
}

std::pair<int, int> parse_size(const std::string& text, const std::string& option, int lo, int hi,
                               const std::string& example) {
  const std::size_t x = text.find('x');
  int a = 0, b = 0;
  if (x == std::string::npos || !parse_exact(text.substr(0, x), a) ||
      !parse_exact(text.substr(x + 1), b))
    throw InputError(option + " " + text + ": expected two whole numbers such as " + example);
  if (a < lo || b < lo || a > hi || b > hi)
    throw InputError(option + " " + text + ": each number must be between " + std::to_string(lo) +
                     " and " + std::to_string(hi));
  return {a, b};
}

}  // namespace sightline::apps
