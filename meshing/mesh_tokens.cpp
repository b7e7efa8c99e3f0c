#include "meshing/mesh_tokens.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/input_error.h"

namespace sightline::meshing {

double parse_number(std::string_view token, const Where& where) {
  double value = 0.0;
  const char* begin = token.data();
  if (!token.empty() && token[0] == '+') ++begin;
  const auto [end, error] = std::from_chars(begin, token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    throw core::InputError(where + ": '" + std::string(token) + "' is not a number");
  }
  if (!std::isfinite(value)) {
    throw core::InputError(where + ": coordinate " + std::string(token) + " is not finite");
  }
  return value;
}

long long parse_integer(std::string_view token, const Where& where, const char* what) {
  long long value = 0;
  const char* begin = token.data();
  if (!token.empty() && token[0] == '+') ++begin;
  const auto [end, error] = std::from_chars(begin, token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    throw core::InputError(where + ": " + what + " '" + std::string(token) +
                           "' is not a whole number");
  }
  return value;
}

glm::dvec3 parse_point(const std::vector<std::string_view>& t, std::size_t first,
                       const Where& where) {
  if (t.size() < first + 3) {
    throw core::InputError(where + ": expected 3 coordinates x y z, found " +
                           std::to_string(t.size() - std::min(t.size(), first)));
  }
  return {parse_number(t[first], where), parse_number(t[first + 1], where),
          parse_number(t[first + 2], where)};
}

void check_index(long long index, std::size_t count, const Where& where) {
  if (index < 0 || static_cast<std::size_t>(index) >= count) {
    throw core::InputError(where + ": vertex index " + std::to_string(index) +
                           " is out of range; " + std::to_string(count) +
                           " vertices are defined (0.." +
                           std::to_string(count == 0 ? 0 : count - 1) + ")");
  }
}

}  // namespace sightline::meshing
