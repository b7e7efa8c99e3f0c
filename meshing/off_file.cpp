#include "meshing/off_file.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include "core/input_error.h"
#include "meshing/mesh_tokens.h"

namespace sightline::meshing {

using core::InputError;

FaceSoup parse_off(std::string_view text, std::string_view source) {
  FaceSoup soup;
  Tokens tokens(text, source, HashComments::yes);
  std::vector<std::string_view> t;
  if (!tokens.next_line(t)) throw core::InputError(std::string(source) + ": the file is empty");
  // The keyword may stand alone or share its line with the counts ("OFF 8 6 12").
  std::size_t first = 0;
  const std::string keyword(t[0]);
  if (keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF") {
    if (keyword != "OFF" && keyword != "COFF" && keyword != "NOFF" && keyword != "CNOFF") {
      throw core::InputError(
          tokens.where() + ": '" + keyword +
          "' is not an OFF variant that sightline reads (OFF, COFF, NOFF, CNOFF)");
    }
    if (t.size() > 1) {
      first = 1;
    } else if (!tokens.next_line(t)) {
      throw core::InputError(std::string(source) +
                             ": the file ends before the vertex and face counts");
    }
  }
  if (t.size() < first + 2) {
    throw core::InputError(tokens.where() + ": expected the counts \"vertices faces edges\"");
  }
  const long long vertices = parse_integer(t[first], tokens.where(), "vertex count");
  const long long faces = parse_integer(t[first + 1], tokens.where(), "face count");
  // Each vertex needs 3 numbers (at least 6 bytes with separators), each face
  // at least "3 a b c" (8 bytes).
  const auto room = static_cast<long long>(tokens.remaining());
  if (vertices < 0 || faces < 0 || vertices > room / 6 + 1 || faces > room / 8 + 1 ||
      vertices * 6 + faces * 8 > room + 16) {
    throw core::InputError(tokens.where() + ": counts of " + std::to_string(vertices) +
                           " vertices and " + std::to_string(faces) +
                           " faces are impossible for the " + std::to_string(room) +
                           " bytes that follow");
  }
  soup.points.reserve(vertices);
  soup.faces.reserve(faces, 3 * faces);
  for (long long v = 0; v < vertices; ++v) {
    if (!tokens.next_line(t)) {
      throw core::InputError(std::string(source) + ": the file ends after " + std::to_string(v) +
                             " of " + std::to_string(vertices) + " vertices");
    }
    soup.points.push_back(parse_point(t, 0, tokens.where()));
  }
  for (long long f = 0; f < faces; ++f) {
    if (!tokens.next_line(t)) {
      throw core::InputError(std::string(source) + ": the file ends after " + std::to_string(f) +
                             " of " + std::to_string(faces) + " faces");
    }
    const long long n = parse_integer(t[0], tokens.where(), "face size");
    if (n < 3) {
      throw core::InputError(tokens.where() + ": a face needs at least 3 vertices, found " +
                             std::to_string(n));
    }
    if (static_cast<long long>(t.size()) < n + 1) {
      throw core::InputError(tokens.where() + ": the face promises " + std::to_string(n) +
                             " vertex indices but gives " + std::to_string(t.size() - 1));
    }
    for (long long i = 1; i <= n; ++i) {
      const long long k = parse_integer(t[i], tokens.where(), "vertex index");
      check_index(k, soup.points.size(), tokens.where());
      soup.faces.add_corner(static_cast<int>(k));
    }
    soup.faces.end_face();
  }
  return soup;
}

}  // namespace sightline::meshing
