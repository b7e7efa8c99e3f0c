#include "meshing/stl_file.h"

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

namespace {

// Binary STL is little-endian whatever the machine.
std::uint32_t little_u32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

}  // namespace

FaceSoup parse_stl(std::string_view bytes, std::string_view source) {
  const std::string src(source);
  FaceSoup soup;
  if (bytes.size() >= 84) {
    const std::uint32_t count = little_u32(bytes.data() + 80);
    if (84 + 50ull * count == bytes.size()) {
      soup.points.reserve(3ull * count);
      ReadProgress progress(source, bytes.size());
      for (std::uint32_t f = 0; f < count; ++f) {
        progress.reached(84 + 50ull * f);
        const char* record = bytes.data() + 84 + 50ull * f;
        for (int v = 0; v < 3; ++v) {
          glm::dvec3 p;
          for (int c = 0; c < 3; ++c) {
            const float value = std::bit_cast<float>(little_u32(record + 12 + 12 * v + 4 * c));
            if (!std::isfinite(value)) {
              throw core::InputError(
                  src + ": byte " + std::to_string(84 + 50ull * f + 12 + 12 * v + 4 * c) +
                  ": triangle " + std::to_string(f) + " has a coordinate that is not finite");
            }
            p[c] = value;
          }
          soup.faces.add_corner(static_cast<int>(soup.points.size()));
          soup.points.push_back(p);
        }
        soup.faces.end_face();
      }
      return soup;
    }
  }
  if (bytes.substr(0, 5) != "solid") {
    throw core::InputError(src + ": neither ASCII STL (no 'solid') nor binary STL (" +
                           std::to_string(bytes.size()) +
                           " bytes do not match 84 + 50 x the triangle count)");
  }
  Tokens tokens(bytes, source, HashComments::no);
  std::vector<std::string_view> t;
  tokens.next_line(t);      // solid NAME
  std::size_t corners = 0;  // of the loop being read
  bool in_loop = false, ended = false;
  while (tokens.next_line(t)) {
    if (t[0] == "facet" || t[0] == "endfacet") continue;
    if (t[0] == "outer") {
      if (in_loop) throw core::InputError(tokens.where() + ": 'outer loop' inside a loop");
      in_loop = true;
      corners = 0;
    } else if (t[0] == "vertex") {
      if (!in_loop) throw core::InputError(tokens.where() + ": a vertex outside 'outer loop'");
      soup.faces.add_corner(static_cast<int>(soup.points.size()));
      soup.points.push_back(parse_point(t, 1, tokens.where()));
      ++corners;
    } else if (t[0] == "endloop") {
      if (!in_loop) throw core::InputError(tokens.where() + ": 'endloop' without 'outer loop'");
      if (corners < 3) {
        throw core::InputError(tokens.where() + ": a facet needs 3 vertices, found " +
                               std::to_string(corners));
      }
      soup.faces.end_face();
      in_loop = false;
    } else if (t[0] == "endsolid") {
      ended = true;
      break;
    } else {
      throw core::InputError(tokens.where() + ": unexpected '" + std::string(t[0]) +
                             "' in ASCII STL");
    }
  }
  if (in_loop || !ended)
    throw core::InputError(src + ": the ASCII STL ends before 'endsolid' (truncated)");
  return soup;
}

}  // namespace sightline::meshing
