#include "meshing/ply_file.h"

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

template <class T>
T load(const unsigned char* bytes) {
  T v;
  std::memcpy(&v, bytes, sizeof v);
  return v;
}

// Reads one value of the data section, ascii or binary.
class PlyReader {
 public:
  PlyReader(std::string_view data, std::string_view source, int format, std::size_t offset)
      : data_(data),
        source_(source),
        format_(format),
        offset_(offset),
        progress_(source, offset + data.size()) {}

  // Reports the progress: the data read up to `position` (call between records).
  void report(std::size_t position) { progress_.reached(offset_ + position); }

  double read(PlyType type) {
    if (format_ == 0) return ascii();
    return decode(take(ply_size(type)), type);
  }
  // The next `size` bytes of binary data; throws when the data ends first.
  const char* take(std::size_t size) {
    if (size > remaining()) {
      throw core::InputError(std::string(source_) + ": the binary data ends at byte " +
                             std::to_string(offset_ + data_.size()) + " inside an element");
    }
    const char* p = data_.data() + at_;
    at_ += size;
    return p;
  }
  // A binary value of the file's byte order.
  double decode(const char* p, PlyType type) const {
    unsigned char bytes[8];
    const int size = ply_size(type);
    std::memcpy(bytes, p, size);
    const bool little = format_ == 1;
    if (little != (std::endian::native == std::endian::little)) std::reverse(bytes, bytes + size);
    switch (type) {
      case PlyType::int8:
        return static_cast<std::int8_t>(bytes[0]);
      case PlyType::uint8:
        return bytes[0];
      case PlyType::int16:
        return load<std::int16_t>(bytes);
      case PlyType::uint16:
        return load<std::uint16_t>(bytes);
      case PlyType::int32:
        return load<std::int32_t>(bytes);
      case PlyType::uint32:
        return load<std::uint32_t>(bytes);
      case PlyType::float32:
        return load<float>(bytes);
      case PlyType::float64:
        return load<double>(bytes);
    }
    return 0.0;
  }
  // Where byte `at` of the data is, in the file.
  std::string where_byte(std::size_t at) const {
    return std::string(source_) + ": byte " + std::to_string(offset_ + at);
  }
  std::size_t position() const { return at_; }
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
    // Most tokens of a mesh are short whole numbers (counts, indices): read
    // exactly as digits; anything else goes to from_chars.
    if (token.size() <= 9) {
      std::uint32_t digits = 0;
      bool whole = true;
      for (const char c : token) {
        whole = whole && c >= '0' && c <= '9';
        digits = digits * 10 + static_cast<std::uint32_t>(c - '0');
      }
      if (whole) return digits;
    }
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
  ReadProgress progress_;
  std::size_t at_ = 0;
  int line_ = 1;
};

}  // namespace

FaceSoup parse_ply(std::string_view bytes, std::string_view source) {
  const std::string src(source);
  if (bytes.substr(0, 3) != "ply")
    throw core::InputError(src + ": not a PLY file (no 'ply' magic)");
  const std::size_t header_end = bytes.find("end_header");
  if (header_end == std::string_view::npos)
    throw core::InputError(src + ": the header has no end_header");
  std::size_t data_start = bytes.find('\n', header_end);
  data_start = data_start == std::string_view::npos ? bytes.size() : data_start + 1;
  Tokens tokens(bytes.substr(0, header_end), source, HashComments::no);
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
    if (is_face) soup.faces.reserve(e.count, 3 * e.count);  // room for triangles, untouched
    if (e.properties.empty()) continue;                     // its entries hold no data to read
    // Binary vertices of scalar properties (the usual layout): records of one
    // size, their extent checked once, each coordinate decoded in place.
    const bool scalar = std::none_of(e.properties.begin(), e.properties.end(),
                                     [](const PlyProperty& p) { return p.list; });
    if (is_vertex && format != 0 && scalar) {
      std::size_t record = 0, offset[3] = {0, 0, 0};
      for (std::size_t i = 0; i < e.properties.size(); ++i) {
        for (int c = 0; c < 3; ++c)
          if (static_cast<int>(i) == xyz[c]) offset[c] = record;
        record += ply_size(e.properties[i].type);
      }
      const std::size_t start = reader.position();
      const char* base = reader.take(record * static_cast<std::size_t>(e.count));
      for (long long k = 0; k < e.count; ++k) {
        const char* at = base + record * static_cast<std::size_t>(k);
        reader.report(start + record * static_cast<std::size_t>(k));
        glm::dvec3 point;
        for (int c = 0; c < 3; ++c) {
          point[c] = reader.decode(at + offset[c], e.properties[xyz[c]].type);
          if (!std::isfinite(point[c])) {
            throw core::InputError(reader.where_byte(start + (at - base) + offset[c]) +
                                   ": vertex " + std::to_string(k) +
                                   " has a coordinate that is not finite");
          }
        }
        soup.points.push_back(point);
      }
      continue;
    }
    for (long long k = 0; k < e.count; ++k) {
      reader.report(reader.position());
      glm::dvec3 point(0.0);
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
          soup.faces.add_corner(static_cast<int>(value));
        }
      }
      if (is_vertex) soup.points.push_back(point);
      if (is_face) soup.faces.end_face();
    }
  }
  return soup;
}

}  // namespace sightline::meshing
