#include "apps/option_values.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "core/input_error.h"

namespace sightline::apps {

namespace {

using core::InputError;

// A whole number or a decimal that fills the text exactly.
template <class T>
bool parse_exact(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && ptr == end;
}

}  // namespace

std::vector<double> parse_numbers(const std::string& text, const std::string& option,
                                  std::size_t count, const std::string& example) {
  std::vector<double> values;
  std::size_t start = 0;
  bool whole = false;  // every field read, to the end of the text
  while (values.size() < count) {
    const std::size_t comma = text.find(',', start);
    double v = 0.0;
    if (!parse_exact(
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start),
            v) ||
        !std::isfinite(v))
      break;
    values.push_back(v);
    if (comma == std::string::npos) {
      whole = true;
      break;
    }
    start = comma + 1;
  }
  if (values.size() != count || !whole) {
    throw core::InputError(option + " " + text + ": expected " +
                           (count == 1
                                ? std::string("a finite number")
                                : std::to_string(count) + " finite numbers separated by commas") +
                           ", such as " + example);
  }
  return values;
}

glm::dvec3 parse_vec3(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, option, 3, "1,2.5,-3");
  return {v[0], v[1], v[2]};
}

glm::dvec2 parse_vec2(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, option, 2, "-0.5,0.25");
  return {v[0], v[1]};
}

std::pair<int, int> parse_size(const std::string& text, const std::string& option, int lo, int hi,
                               const std::string& example) {
  const std::size_t x = text.find('x');
  int a = 0, b = 0;
  if (x == std::string::npos || !parse_exact(text.substr(0, x), a) ||
      !parse_exact(text.substr(x + 1), b))
    throw core::InputError(option + " " + text + ": expected two whole numbers such as " + example);
  if (a < lo || b < lo || a > hi || b > hi)
    throw core::InputError(option + " " + text + ": each number must be between " +
                           std::to_string(lo) + " and " + std::to_string(hi));
  return {a, b};
}

meshing::TessellationOptions grid_options(const std::string& grid) {
  meshing::TessellationOptions options;
  if (grid.empty()) return options;
  const auto [u, v] = parse_size(grid, "--grid", 1, 1024, "16x16");
  options.grid_u = u;
  options.grid_v = v;
  return options;
}

}  // namespace sightline::apps
