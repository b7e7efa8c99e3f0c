#include "meshing/obj_file.h"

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

// A 1-based or negative (relative to the end) OBJ reference to one of the
// `count` elements read so far, as a 0-based index; `what` names it in errors
// ("vertex", "texture coordinate", "normal") and `line` is the v, vt or vn
// keyword that defines such elements.
long long obj_reference(std::string_view token, std::size_t count, const char* what,
                        const char* line, const Where& where) {
  long long k = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), k);
  if (error != std::errc() || end != token.data() + token.size())  // "+5", or an error thrown
    k = parse_integer(token, where, (std::string(what) + " index").c_str());
  const long long n = static_cast<long long>(count);
  const long long zero_based = k > 0 ? k - 1 : n + k;
  if (k == 0 || zero_based < 0 || zero_based >= n)
    throw core::InputError(where + ": " + what + " index " + std::to_string(k) +
                           " is out of range; " + std::to_string(count) + " " + line +
                           " lines come before this face (indices 1.." + std::to_string(count) +
                           " or -1..-" + std::to_string(count) + ")");
  return zero_based;
}

// Checks that a v, vt or vn line holds one of the allowed numbers of values,
// each a finite number.
void check_values(const std::vector<std::string_view>& t, std::initializer_list<std::size_t> counts,
                  const char* expected, const Where& where) {
  const std::size_t n = t.size() - 1;
  if (std::find(counts.begin(), counts.end(), n) == counts.end())
    throw core::InputError(where + ": '" + std::string(t[0]) + "' with " + std::to_string(n) +
                           " values; expected " + expected);
  for (std::size_t i = 1; i < t.size(); ++i) parse_number(t[i], where);
}

}  // namespace

namespace {

// The number of lines that start with the keyword `v` and with `f`: room for
// the points and faces reserved before parsing, so that a big file's arrays
// are not copied as they grow.
std::pair<std::size_t, std::size_t> count_vertex_and_face_lines(std::string_view text) {
  std::size_t vertices = 0, faces = 0;
  for (std::size_t at = 0; at + 1 < text.size();) {
    const bool keyword = core::is_space(text[at + 1]);
    vertices += keyword && text[at] == 'v';
    faces += keyword && text[at] == 'f';
    const void* end = std::memchr(text.data() + at, '\n', text.size() - at);
    if (!end) break;
    at = static_cast<std::size_t>(static_cast<const char*>(end) - text.data()) + 1;
  }
  return {vertices, faces};
}

}  // namespace

FaceSoup parse_obj(std::string_view text, std::string_view source) {
  FaceSoup soup;
  const auto [vertex_lines, face_lines] = count_vertex_and_face_lines(text);
  soup.points.reserve(vertex_lines);
  soup.faces.reserve(face_lines, 3 * face_lines);
  Tokens tokens(text, source, HashComments::yes);
  std::vector<std::string_view> t;
  std::size_t texture_coordinates = 0, normals = 0;
  while (tokens.next_line(t)) {
    if (t[0] == "v") {
      check_values(t, {3, 4, 6, 7}, "x y z, x y z w or x y z r g b", tokens.where());
      soup.points.push_back(parse_point(t, 1, tokens.where()));
    } else if (t[0] == "vt") {
      check_values(t, {1, 2, 3}, "u, u v or u v w", tokens.where());
      ++texture_coordinates;
    } else if (t[0] == "vn") {
      check_values(t, {3}, "x y z", tokens.where());
      ++normals;
    } else if (t[0] == "f") {
      if (t.size() < 4) {
        throw core::InputError(tokens.where() + ": a face needs at least 3 vertices, found " +
                               std::to_string(t.size() - 1));
      }
      int form = -1;  // the fields of the first corner: v, v/vt, v/vt/vn or v//vn
      for (std::size_t i = 1; i < t.size(); ++i) {
        // v[/vt[/vn]], each part checked against what was read before the face.
        std::string_view parts[3];
        int fields = 0;
        std::string_view rest = t[i];
        for (;;) {
          const auto slash = rest.find('/');
          if (fields == 3)
            throw core::InputError(tokens.where() + ": face vertex '" + std::string(t[i]) +
                                   "' has more than 3 fields (v/vt/vn)");
          parts[fields++] = rest.substr(0, slash);
          if (slash == std::string_view::npos) break;
          rest = rest.substr(slash + 1);
        }
        const int shape = (fields << 2) | (!parts[1].empty() ? 2 : 0) | (fields == 3 ? 1 : 0);
        if (form < 0) form = shape;
        if (shape != form)
          throw core::InputError(tokens.where() + ": face vertex '" + std::string(t[i]) +
                                 "' is not of the form of the face's first ('" + std::string(t[1]) +
                                 "')");
        if (fields == 2 && parts[1].empty())
          throw core::InputError(tokens.where() + ": face vertex '" + std::string(t[i]) +
                                 "' has an empty texture coordinate index");
        if (fields >= 2 && !parts[1].empty())
          obj_reference(parts[1], texture_coordinates, "texture coordinate", "vt", tokens.where());
        if (fields == 3) obj_reference(parts[2], normals, "normal", "vn", tokens.where());
        soup.faces.add_corner(static_cast<int>(
            obj_reference(parts[0], soup.points.size(), "vertex", "v", tokens.where())));
      }
      soup.faces.end_face();
    }
    // g, o, s, usemtl, mtllib, l, p and the rest: not geometry that sightline uses.
  }
  return soup;
}

}  // namespace sightline::meshing
