// Mesh files, parsed here rather than by OpenMesh's readers, which accept
// out-of-range indices, drop NaN vertices silently, spin on short OFF files and
// allocate whatever a header promises. Each parser: 1. reads the header and
// checks every count against what the remaining bytes can hold; 2. reads
// vertices, refusing numbers that are malformed or not finite; 3. reads faces,
// refusing indices out of range and faces of fewer than 3 vertices; 4. refuses
// a file without faces. The polyhedron is then built by weld().
#include "meshing/mesh_file.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/atomic_write.h"
#include "core/input_error.h"
#include "core/input_file.h"

namespace sightline::meshing {

using core::InputError;

namespace {

// --- text -------------------------------------------------------------------

// Whitespace-separated tokens with their line numbers; '#' starts a comment
// when `comments` is set.
class Tokens {
 public:
  Tokens(std::string_view text, std::string_view source, bool comments)
      : text_(text), source_(source), comments_(comments) {}

  bool next_line(std::vector<std::string_view>& tokens) {
    tokens.clear();
    while (at_ < text_.size()) {
      std::size_t end = text_.find('\n', at_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(at_, end - at_);
      at_ = end + 1;
      ++line_;
      if (comments_) line = line.substr(0, line.find('#'));
      split(line, tokens);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  int line() const { return line_; }
  std::size_t remaining() const { return at_ < text_.size() ? text_.size() - at_ : 0; }
  std::string where() const { return std::string(source_) + ":" + std::to_string(line_); }

 private:
  static void split(std::string_view line, std::vector<std::string_view>& tokens) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && core::is_space(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !core::is_space(line[j])) ++j;
      if (j > i) tokens.push_back(line.substr(i, j - i));
      i = j;
    }
  }
  std::string_view text_, source_;
  bool comments_;
  std::size_t at_ = 0;
  int line_ = 0;
};

double parse_number(std::string_view token, const std::string& where) {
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

long long parse_integer(std::string_view token, const std::string& where, const char* what) {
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
                       const std::string& where) {
  if (t.size() < first + 3) {
    throw core::InputError(where + ": expected 3 coordinates x y z, found " +
                           std::to_string(t.size() - std::min(t.size(), first)));
  }
  return {parse_number(t[first], where), parse_number(t[first + 1], where),
          parse_number(t[first + 2], where)};
}

void check_index(long long index, std::size_t count, const std::string& where) {
  if (index < 0 || static_cast<std::size_t>(index) >= count) {
    throw core::InputError(where + ": vertex index " + std::to_string(index) +
                           " is out of range; " + std::to_string(count) +
                           " vertices are defined (0.." +
                           std::to_string(count == 0 ? 0 : count - 1) + ")");
  }
}

// --- OBJ --------------------------------------------------------------------

// A 1-based or negative (relative to the end) OBJ reference to one of the
// `count` elements read so far, as a 0-based index; `what` names it in errors
// ("vertex", "texture coordinate", "normal") and `line` is the v, vt or vn
// keyword that defines such elements.
long long obj_reference(std::string_view token, std::size_t count, const char* what,
                        const char* line, const std::string& where) {
  const long long k = parse_integer(token, where, (std::string(what) + " index").c_str());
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
                  const char* expected, const std::string& where) {
  const std::size_t n = t.size() - 1;
  if (std::find(counts.begin(), counts.end(), n) == counts.end())
    throw core::InputError(where + ": '" + std::string(t[0]) + "' with " + std::to_string(n) +
                           " values; expected " + expected);
  for (std::size_t i = 1; i < t.size(); ++i) parse_number(t[i], where);
}

FaceSoup parse_obj(std::string_view text, std::string_view source) {
  FaceSoup soup;
  Tokens tokens(text, source, true);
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
      std::vector<int> face;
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
        face.push_back(static_cast<int>(
            obj_reference(parts[0], soup.points.size(), "vertex", "v", tokens.where())));
      }
      soup.faces.push_back(std::move(face));
    }
    // g, o, s, usemtl, mtllib, l, p and the rest: not geometry that sightline uses.
  }
  return soup;
}

// --- OFF --------------------------------------------------------------------

FaceSoup parse_off(std::string_view text, std::string_view source) {
  FaceSoup soup;
  Tokens tokens(text, source, true);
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
    std::vector<int> face;
    for (long long i = 1; i <= n; ++i) {
      const long long k = parse_integer(t[i], tokens.where(), "vertex index");
      check_index(k, soup.points.size(), tokens.where());
      face.push_back(static_cast<int>(k));
    }
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

// --- PLY --------------------------------------------------------------------

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

bool ply_type(std::string_view name, PlyType& type) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::int8},      {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},    {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16},  {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},    {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32},  {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const auto& [n, t] : names) {
    if (name == n) {
      type = t;
      return true;
    }
  }
  return false;
}

int ply_size(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 1;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;
  bool list = false;
  PlyType count_type = PlyType::uint8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

// Reads one value of the data section, ascii or binary.
class PlyReader {
 public:
  PlyReader(std::string_view data, std::string_view source, int format, std::size_t offset)
      : data_(data), source_(source), format_(format), offset_(offset) {}

  double read(PlyType type) {
    if (format_ == 0) return ascii();
    const int size = ply_size(type);
    if (at_ + size > data_.size()) {
      throw core::InputError(std::string(source_) + ": the binary data ends at byte " +
                             std::to_string(offset_ + data_.size()) + " inside an element");
    }
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + at_, size);
    at_ += size;
    const bool little = format_ == 1;
    if (little != (std::endian::native == std::endian::little)) std::reverse(bytes, bytes + size);
    switch (type) {
      case PlyType::int8:
        return static_cast<std::int8_t>(bytes[0]);
      case PlyType::uint8:
        return bytes[0];
      case PlyType::int16: {
        std::int16_t v;
        std::memcpy(&v, bytes, 2);
        return v;
      }
      case PlyType::uint16: {
        std::uint16_t v;
        std::memcpy(&v, bytes, 2);
        return v;
      }
      case PlyType::int32: {
        std::int32_t v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case PlyType::uint32: {
        std::uint32_t v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case PlyType::float32: {
        float v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case PlyType::float64: {
        double v;
        std::memcpy(&v, bytes, 8);
        return v;
      }
    }
    return 0.0;
  }
  std::string where() const {
    return std::string(source_) + (format_ == 0 ? ": data line " + std::to_string(line_)
                                                : ": byte " + std::to_string(offset_ + at_));
  }
  std::size_t remaining() const { return data_.size() - std::min(at_, data_.size()); }

 private:
  double ascii() {
    while (at_ < data_.size() && core::is_space(data_[at_])) {
      if (data_[at_] == '\n') ++line_;
      ++at_;
    }
    if (at_ >= data_.size())
      throw core::InputError(std::string(source_) + ": the data ends inside an element");
    std::size_t end = at_;
    while (end < data_.size() && !core::is_space(data_[end])) ++end;
    const std::string_view token = data_.substr(at_, end - at_);
    at_ = end;
    double value = 0.0;
    const char* begin = token.data();
    if (token[0] == '+') ++begin;
    const auto [stop, error] = std::from_chars(begin, token.data() + token.size(), value);
    if (error != std::errc() || stop != token.data() + token.size()) {
      throw core::InputError(where() + ": '" + std::string(token) + "' is not a number");
    }
    return value;
  }
  std::string_view data_, source_;
  int format_;  // 0 ascii, 1 little endian, 2 big endian
  std::size_t offset_;
  std::size_t at_ = 0;
  int line_ = 1;
};

FaceSoup parse_ply(std::string_view bytes, std::string_view source) {
  const std::string src(source);
  if (bytes.substr(0, 3) != "ply")
    throw core::InputError(src + ": not a PLY file (no 'ply' magic)");
  const std::size_t header_end = bytes.find("end_header");
  if (header_end == std::string_view::npos)
    throw core::InputError(src + ": the header has no end_header");
  std::size_t data_start = bytes.find('\n', header_end);
  data_start = data_start == std::string_view::npos ? bytes.size() : data_start + 1;
  Tokens tokens(bytes.substr(0, header_end), source, false);
  std::vector<std::string_view> t;
  int format = -1;
  std::vector<PlyElement> elements;
  tokens.next_line(t);  // "ply"
  while (tokens.next_line(t)) {
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2)
        throw core::InputError(tokens.where() + ": the format line names no format");
      if (t[1] == "ascii")
        format = 0;
      else if (t[1] == "binary_little_endian")
        format = 1;
      else if (t[1] == "binary_big_endian")
        format = 2;
      else
        throw core::InputError(tokens.where() + ": unknown PLY format '" + std::string(t[1]) + "'");
    } else if (t[0] == "element") {
      if (t.size() != 3)
        throw core::InputError(tokens.where() + ": expected \"element NAME COUNT\"");
      const long long count = parse_integer(t[2], tokens.where(), "element count");
      if (count < 0)
        throw core::InputError(tokens.where() + ": element count " + std::to_string(count) +
                               " is negative");
      elements.push_back({std::string(t[1]), count, {}});
    } else if (t[0] == "property") {
      if (elements.empty()) {
        throw core::InputError(tokens.where() + ": a property comes before any element");
      }
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list") {
        if (!ply_type(t[2], p.count_type) || !ply_type(t[3], p.type)) {
          throw core::InputError(tokens.where() + ": unknown property type in '" +
                                 std::string(t[2]) + " " + std::string(t[3]) + "'");
        }
        if (p.count_type == PlyType::float32 || p.count_type == PlyType::float64) {
          throw core::InputError(tokens.where() + ": a list count must have an integer type");
        }
        p.list = true;
        p.name = t[4];
      } else if (t.size() == 3) {
        if (!ply_type(t[1], p.type)) {
          throw core::InputError(tokens.where() + ": unknown property type '" + std::string(t[1]) +
                                 "'");
        }
        p.name = t[2];
      } else {
        throw core::InputError(
            tokens.where() +
            ": expected \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\"");
      }
      elements.back().properties.push_back(p);
    } else {
      throw core::InputError(tokens.where() + ": unknown header line '" + std::string(t[0]) + "'");
    }
  }
  if (format < 0) throw core::InputError(src + ": the header has no format line");
  const std::string_view data = bytes.substr(data_start);
  // Every element's fixed part takes at least 1 byte (ascii: 2) per property.
  long long minimum = 0;
  for (const auto& e : elements) {
    long long per = 0;
    for (const auto& p : e.properties)
      per += format == 0 ? 2 : ply_size(p.list ? p.count_type : p.type);
    if (per > 0 && e.count > static_cast<long long>(data.size()) / per + 1) {
      throw core::InputError(src + ": element " + e.name + " promises " + std::to_string(e.count) +
                             " entries, more than the " + std::to_string(data.size()) +
                             " bytes of data can hold");
    }
    minimum += per * e.count;
  }
  if (minimum > static_cast<long long>(data.size()) + 1) {
    throw core::InputError(src + ": the header promises more data than the file holds");
  }
  FaceSoup soup;
  PlyReader reader(data, source, format, data_start);
  bool have_vertices = false;
  for (const auto& e : elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    int xyz[3] = {-1, -1, -1};
    int indices = -1;
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
      const auto& name = e.properties[i].name;
      if (name == "x") xyz[0] = static_cast<int>(i);
      if (name == "y") xyz[1] = static_cast<int>(i);
      if (name == "z") xyz[2] = static_cast<int>(i);
      if (e.properties[i].list && (name == "vertex_indices" || name == "vertex_index"))
        indices = static_cast<int>(i);
    }
    if (is_vertex) {
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
        throw core::InputError(src + ": the vertex element lacks x, y or z");
      soup.points.reserve(e.count);
      have_vertices = true;
    }
    if (is_face && indices < 0)
      throw core::InputError(src + ": the face element has no vertex_indices list");
    if (is_face && !have_vertices)
      throw core::InputError(src + ": the face element comes before the vertex element");
    if (e.properties.empty()) continue;  // its entries hold no data to read
    for (long long k = 0; k < e.count; ++k) {
      glm::dvec3 point(0.0);
      std::vector<int> face;
      for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const auto& p = e.properties[i];
        if (!p.list) {
          const double value = reader.read(p.type);
          for (int c = 0; c < 3; ++c) {
            if (is_vertex && static_cast<int>(i) == xyz[c]) {
              if (!std::isfinite(value)) {
                throw core::InputError(reader.where() + ": vertex " + std::to_string(k) +
                                       " has a coordinate that is not finite");
              }
              point[c] = value;
            }
          }
          continue;
        }
        const double count = reader.read(p.count_type);
        // Each item takes its size in binary, at least 2 bytes in ascii.
        const double item = format == 0 ? 2.0 : ply_size(p.type);
        if (count < 0 || count != std::floor(count) ||
            count * item > static_cast<double>(reader.remaining()) + 1) {
          throw core::InputError(reader.where() + ": list length " + core::format_number(count) +
                                 " is impossible here");
        }
        const int n = static_cast<int>(count);
        const bool wanted = is_face && static_cast<int>(i) == indices;
        if (wanted && n < 3) {
          throw core::InputError(reader.where() + ": face " + std::to_string(k) + " has " +
                                 std::to_string(n) + " vertices; a face needs at least 3");
        }
        for (int j = 0; j < n; ++j) {
          const double value = reader.read(p.type);
          if (!wanted) continue;
          if (value != std::floor(value)) {
            throw core::InputError(reader.where() + ": vertex index " + core::format_number(value) +
                                   " is not a whole number");
          }
          if (value < 0 || value >= static_cast<double>(soup.points.size())) {
            throw core::InputError(reader.where() + ": vertex index " + core::format_number(value) +
                                   " is out of range; " + std::to_string(soup.points.size()) +
                                   " vertices are defined");
          }
          face.push_back(static_cast<int>(value));
        }
      }
      if (is_vertex) soup.points.push_back(point);
      if (is_face) soup.faces.push_back(std::move(face));
    }
  }
  return soup;
}

// --- STL --------------------------------------------------------------------

// Binary STL is little-endian whatever the machine.
std::uint32_t little_u32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

FaceSoup parse_stl(std::string_view bytes, std::string_view source) {
  const std::string src(source);
  FaceSoup soup;
  if (bytes.size() >= 84) {
    const std::uint32_t count = little_u32(bytes.data() + 80);
    if (84 + 50ull * count == bytes.size()) {
      soup.points.reserve(3ull * count);
      for (std::uint32_t f = 0; f < count; ++f) {
        const char* record = bytes.data() + 84 + 50ull * f;
        std::vector<int> face;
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
          face.push_back(static_cast<int>(soup.points.size()));
          soup.points.push_back(p);
        }
        soup.faces.push_back(std::move(face));
      }
      return soup;
    }
  }
  if (bytes.substr(0, 5) != "solid") {
    throw core::InputError(src + ": neither ASCII STL (no 'solid') nor binary STL (" +
                           std::to_string(bytes.size()) +
                           " bytes do not match 84 + 50 x the triangle count)");
  }
  Tokens tokens(bytes, source, false);
  std::vector<std::string_view> t;
  tokens.next_line(t);  // solid NAME
  std::vector<int> face;
  bool in_loop = false, ended = false;
  while (tokens.next_line(t)) {
    if (t[0] == "facet" || t[0] == "endfacet") continue;
    if (t[0] == "outer") {
      if (in_loop) throw core::InputError(tokens.where() + ": 'outer loop' inside a loop");
      in_loop = true;
      face.clear();
    } else if (t[0] == "vertex") {
      if (!in_loop) throw core::InputError(tokens.where() + ": a vertex outside 'outer loop'");
      face.push_back(static_cast<int>(soup.points.size()));
      soup.points.push_back(parse_point(t, 1, tokens.where()));
    } else if (t[0] == "endloop") {
      if (!in_loop) throw core::InputError(tokens.where() + ": 'endloop' without 'outer loop'");
      if (face.size() < 3) {
        throw core::InputError(tokens.where() + ": a facet needs 3 vertices, found " +
                               std::to_string(face.size()));
      }
      soup.faces.push_back(face);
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

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

namespace {

std::optional<MeshFormat> find_mesh_format(const std::filesystem::path& path) {
  const std::string ext = core::lower_extension(path);
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".off") return MeshFormat::off;
  if (ext == ".ply") return MeshFormat::ply;
  if (ext == ".stl") return MeshFormat::stl;
  return std::nullopt;
}

}  // namespace

MeshFormat mesh_format(const std::filesystem::path& path) {
  if (const auto format = find_mesh_format(path)) return *format;
  throw core::InputError(path.string() + ": unknown mesh format '" + core::lower_extension(path) +
                         "'; mesh files end in .obj, .off, .ply or .stl");
}

bool is_mesh_path(const std::filesystem::path& path) {
  return find_mesh_format(path).has_value();
}

FaceSoup parse_mesh(std::string_view bytes, MeshFormat format, std::string_view source) {
  FaceSoup soup;
  switch (format) {
    case MeshFormat::obj:
      soup = parse_obj(bytes, source);
      break;
    case MeshFormat::off:
      soup = parse_off(bytes, source);
      break;
    case MeshFormat::ply:
      soup = parse_ply(bytes, source);
      break;
    case MeshFormat::stl:
      soup = parse_stl(bytes, source);
      break;
  }
  if (soup.faces.empty()) throw core::InputError(std::string(source) + ": the file holds no faces");
  return soup;
}

namespace {

// The polyhedron of a parsed soup (see mesh_from_bytes).
Polyhedron weld_mesh(const FaceSoup& soup, MeshFormat format, std::string_view source,
                     WeldReport* report) {
  WeldOptions options;
  options.orient = false;
  options.merge = format == MeshFormat::stl;  // STL repeats each corner per triangle
  WeldReport local;
  Polyhedron mesh = weld(soup, options, report ? report : &local);
  if (mesh.n_faces() == 0) {
    throw core::InputError(std::string(source) +
                           ": every face of the file is degenerate (no area)");
  }
  return mesh;
}

}  // namespace

Polyhedron mesh_from_bytes(std::string_view bytes, MeshFormat format, std::string_view source,
                           WeldReport* report) {
  return weld_mesh(parse_mesh(bytes, format, source), format, source, report);
}

Polyhedron read_mesh(const std::filesystem::path& path, WeldReport* report) {
  const MeshFormat format = mesh_format(path);
  // The file's text is released before the weld builds the mesh.
  const FaceSoup soup = parse_mesh(core::read_input_file(path, "mesh"), format, path.string());
  return weld_mesh(soup, format, path.string(), report);
}

std::string format_mesh(const Polyhedron& mesh, MeshFormat format,
                        const MeshWriteOptions& options) {
  std::string out;
  const bool normals = mesh.has_vertex_normals();
  auto point = [&](auto v) { return mesh.point(v); };
  switch (format) {
    case MeshFormat::obj:
      out += "# sightline\n";
      for (auto v : mesh.vertices()) {
        const auto p = point(v);
        out += "v " + number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
      }
      if (normals) {
        for (auto v : mesh.vertices()) {
          const auto n = mesh.normal(v);
          out += "vn " + number(n[0]) + " " + number(n[1]) + " " + number(n[2]) + "\n";
        }
      }
      for (auto f : mesh.faces()) {
        out += "f";
        for (auto v : f.vertices()) {
          const std::string i = std::to_string(v.idx() + 1);
          out += " " + (normals ? i + "//" + i : i);
        }
        out += "\n";
      }
      break;
    case MeshFormat::off:
      out += "OFF\n" + std::to_string(mesh.n_vertices()) + " " + std::to_string(mesh.n_faces()) +
             " " + std::to_string(mesh.n_edges()) + "\n";
      for (auto v : mesh.vertices()) {
        const auto p = point(v);
        out += number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
      }
      for (auto f : mesh.faces()) {
        out += std::to_string(f.valence());
        for (auto v : f.vertices()) out += " " + std::to_string(v.idx());
        out += "\n";
      }
      break;
    case MeshFormat::ply: {
      const bool ascii = options.encoding == MeshEncoding::ascii;
      out += std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") +
             " 1.0\ncomment sightline\nelement vertex " + std::to_string(mesh.n_vertices()) +
             "\nproperty double x\nproperty double y\nproperty double z\n";
      if (normals) out += "property double nx\nproperty double ny\nproperty double nz\n";
      out += "element face " + std::to_string(mesh.n_faces()) +
             "\nproperty list uchar int vertex_indices\nend_header\n";
      if (ascii) {
        for (auto v : mesh.vertices()) {
          const auto p = point(v);
          out += number(p[0]) + " " + number(p[1]) + " " + number(p[2]);
          if (normals) {
            const auto n = mesh.normal(v);
            out += " " + number(n[0]) + " " + number(n[1]) + " " + number(n[2]);
          }
          out += "\n";
        }
        for (auto f : mesh.faces()) {
          out += std::to_string(f.valence());
          for (auto v : f.vertices()) out += " " + std::to_string(v.idx());
          out += "\n";
        }
        break;
      }
      // Binary little-endian (the machine's order, checked at compile time).
      static_assert(std::endian::native == std::endian::little);
      std::size_t corners = 0;
      for (auto f : mesh.faces()) corners += f.valence();
      out.reserve(out.size() + mesh.n_vertices() * (normals ? 48 : 24) + mesh.n_faces() +
                  4 * corners);
      auto put = [&out](const void* data, std::size_t size) {
        out.append(static_cast<const char*>(data), size);
      };
      for (auto v : mesh.vertices()) {
        put(point(v).data(), 24);
        if (normals) put(mesh.normal(v).data(), 24);
      }
      for (auto f : mesh.faces()) {
        if (f.valence() > 255)
          throw core::InputError(
              "a face of " + std::to_string(f.valence()) +
              " vertices does not fit a PLY face (at most 255); write OBJ or OFF");
        const auto count = static_cast<std::uint8_t>(f.valence());
        put(&count, 1);
        for (auto v : f.vertices()) {
          const std::int32_t i = v.idx();
          put(&i, 4);
        }
      }
      break;
    }
    case MeshFormat::stl: {
      std::vector<std::array<OpenMesh::Vec3d, 3>> triangles;
      for (auto f : mesh.faces()) {
        std::vector<OpenMesh::Vec3d> p;
        for (auto v : f.vertices()) p.push_back(point(v));
        for (std::size_t i = 1; i + 1 < p.size(); ++i) triangles.push_back({p[0], p[i], p[i + 1]});
      }
      out.assign(80, '\0');
      std::memcpy(out.data(), "sightline binary STL", 20);
      auto put = [&out](const void* data, std::size_t size) {
        out.append(static_cast<const char*>(data), size);
      };
      const std::uint32_t count = static_cast<std::uint32_t>(triangles.size());
      put(&count, 4);
      for (const auto& tri : triangles) {
        const OpenMesh::Vec3d n = OpenMesh::cross(tri[1] - tri[0], tri[2] - tri[0]);
        const double length = n.norm();
        const float normal[3] = {static_cast<float>(length > 0 ? n[0] / length : 0),
                                 static_cast<float>(length > 0 ? n[1] / length : 0),
                                 static_cast<float>(length > 0 ? n[2] / length : 0)};
        put(normal, 12);
        for (const auto& p : tri) {
          const float xyz[3] = {static_cast<float>(p[0]), static_cast<float>(p[1]),
                                static_cast<float>(p[2])};
          put(xyz, 12);
        }
        const std::uint16_t attribute = 0;
        put(&attribute, 2);
      }
      break;
    }
  }
  return out;
}

void write_mesh(const Polyhedron& mesh, const std::filesystem::path& path,
                const MeshWriteOptions& options) {
  const MeshFormat format = mesh_format(path);
  core::atomic_write_text(path, format_mesh(mesh, format, options));
}

}  // namespace sightline::meshing
