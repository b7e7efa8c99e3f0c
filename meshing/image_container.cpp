// What an image container claims, checked before decoding (see
// image_container.h). Layouts: PNG, ISO/IEC 15948 section 5 (signature, then
// chunks of a 4-byte big-endian length, a 4-byte type, the data and a 4-byte
// CRC, up to IEND); OpenEXR, "The OpenEXR File Layout" (magic number, version
// and flags, then per part a header of attributes, each a name, a type name,
// a 4-byte little-endian size and the value, ended by an empty name; a
// multi-part file ends its list of headers with one more empty name; a chlist
// value lists channels, each a name and 16 bytes of type and sampling).
#include "meshing/image_container.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "core/input_error.h"
#include "meshing/raster.h"

namespace sightline::meshing {

namespace {

using core::InputError;

// A name from the file, printable.
std::string printable(std::string_view text) {
  std::string name(text);
  for (char& c : name)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return name;
}

std::uint32_t big_endian32(std::string_view bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

std::uint32_t little_endian32(std::string_view bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 4; i-- > 0;)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

void check_png_chunks(std::string_view bytes, const std::string& where) {
  constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.substr(0, kSignature.size()) != kSignature) return;
  std::size_t at = kSignature.size();
  while (at + 8 <= bytes.size()) {
    const std::uint32_t length = big_endian32(bytes, at);
    const std::string type = printable(bytes.substr(at + 4, 4));
    const std::size_t left = bytes.size() - at - 8;
    if (length > left || left - length < 4)
      throw core::InputError(
          where + ": PNG chunk '" + type + "' at byte " + std::to_string(at) + " claims " +
          std::to_string(length) + " bytes of data, but " + std::to_string(left) +
          " bytes follow (with its 4-byte CRC); the file is truncated or corrupt");
    if (type == "IEND") return;
    at += 12 + std::size_t{length};
  }
}

// The null-terminated name at `at`, of at most `longest` characters, or
// nothing when the file ends first (the decoder's to report). A longer name is
// refused: OpenEXR would read on from the middle of it, and what it then takes
// for sizes is not what was checked here.
std::optional<std::string_view> exr_name(std::string_view bytes, std::size_t at,
                                         std::size_t longest, const std::string& where) {
  const std::size_t end = bytes.find('\0', at);
  if (end != std::string_view::npos && end - at <= longest) return bytes.substr(at, end - at);
  if (bytes.size() - at <= longest) return std::nullopt;
  throw core::InputError(where + ": EXR header name at byte " + std::to_string(at) + " ('" +
                         printable(bytes.substr(at, longest)) + "...') is longer than " +
                         std::to_string(longest) + " characters" +
                         (longest < 255 ? " (the file does not set the long-names flag)" : "") +
                         "; the file is corrupt");
}

// The size of a value of one of OpenEXR's fixed-size attribute types, or 0.
// OpenEXR reads such a value by its type, whatever size the file gives it.
std::size_t exr_fixed_size(std::string_view type) {
  struct Fixed {
    std::string_view type;
    std::size_t size;
  };
  static constexpr Fixed kFixed[] = {{"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
                                     {"compression", 1}, {"double", 8},   {"envmap", 1},
                                     {"float", 4},       {"int", 4},      {"keycode", 28},
                                     {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
                                     {"m44f", 64},       {"m44d", 128},   {"rational", 8},
                                     {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
                                     {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
                                     {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
  for (const Fixed& fixed : kFixed)
    if (fixed.type == type) return fixed.size;
  return 0;
}

// One attribute's value, `value` (its bytes, as its size says) at byte `at`:
// each type read by its own layout must fill exactly that size, since OpenEXR
// reads on from where the layout ends.
void check_exr_value(std::string_view value, std::size_t at, std::string_view name,
                     std::string_view type, std::size_t longest, const std::string& where) {
  const auto refuse = [&](const std::string& why) {
    throw core::InputError(where + ": EXR header attribute '" + printable(name) + "' (type '" +
                           printable(type) + "') at byte " + std::to_string(at) + " " + why +
                           "; the file is corrupt");
  };
  if (const std::size_t fixed = exr_fixed_size(type); fixed != 0 && value.size() != fixed)
    refuse("has size " + std::to_string(value.size()) + "; a " + std::string(type) + " value is " +
           std::to_string(fixed) + " bytes");
  if (name == "dataWindow" && type == "box2i") {
    // The window's size, before OpenEXR sizes its line buffers by it.
    std::int64_t corner[4];
    for (std::size_t i = 0; i < 4; ++i)
      corner[i] = static_cast<std::int32_t>(little_endian32(value, 4 * i));
    const std::string problem =
        raster_size_problem(corner[2] - corner[0] + 1, corner[3] - corner[1] + 1);
    if (!problem.empty()) refuse("is a data window whose " + problem);
  }
  if (type == "tiledesc") {
    // Tile width and height, then the level mode, checked before OpenImageIO
    // sizes its tile buffer by them.
    const std::string problem =
        tile_size_problem(little_endian32(value, 0), little_endian32(value, 4));
    if (!problem.empty()) refuse("describes " + problem);
  }
  if (type == "chlist") {
    // Channels: a name, a 4-byte pixel type, a linear flag, 3 reserved bytes
    // and two 4-byte sampling rates each; an empty name ends the list.
    std::size_t c = 0;
    while (c < value.size() && value[c] != '\0') {
      const auto channel = exr_name(value, c, longest, where);
      if (!channel || c + channel->size() + 1 + 16 > value.size()) break;
      const auto pixels =
          static_cast<std::int32_t>(little_endian32(value, c + channel->size() + 1));
      if (pixels < 0 || pixels > 2)
        refuse("has channel '" + printable(*channel) + "' of pixel type " + std::to_string(pixels) +
               "; OpenEXR knows 0 (uint), 1 (half) and 2 (float)");
      c += channel->size() + 1 + 16;
    }
    // OpenEXR reads channels up to the empty name, whatever the size says.
    if (c + 1 != value.size() || value[c] != '\0')
      refuse("does not end its channel list at its size");
  }
  if (type == "floatvector" && value.size() % 4 != 0)  // OpenEXR reads size / 4 floats
    refuse("has size " + std::to_string(value.size()) + ", not a whole number of 4-byte floats");
  if (type == "stringvector") {
    for (std::size_t c = 0; c < value.size();) {
      const auto length = static_cast<std::int32_t>(
          c + 4 <= value.size() ? little_endian32(value, c) : 0xffffffffu);
      if (length < 0 || std::size_t(length) > value.size() - std::min(value.size(), c + 4))
        refuse("holds a string longer than its size");
      c += 4 + std::size_t(length);
    }
  }
  if (type == "preview") {
    // Width, height, then 4 bytes per pixel.
    const std::uint64_t pixels =
        value.size() < 8 ? 0 : std::uint64_t(little_endian32(value, 0)) * little_endian32(value, 4);
    if (value.size() < 8 || 8 + 4 * pixels != value.size())
      refuse("has size " + std::to_string(value.size()) +
             ", not that of the preview image it describes");
  }
}

void check_exr_attributes(std::string_view bytes, const std::string& where) {
  constexpr std::string_view kMagic("\x76\x2f\x31\x01", 4);
  if (bytes.size() < 8 || bytes.substr(0, 4) != kMagic) return;
  const std::uint32_t flags = little_endian32(bytes, 4);
  const std::size_t longest = (flags & 0x400u) ? 255 : 31;  // long attribute names
  const bool multipart = (flags & 0x1000u) != 0;
  std::size_t at = 8;
  for (bool first = true; at < bytes.size(); first = false) {
    if (!first && (!multipart || bytes[at] == '\0')) return;  // the last header has ended
    // One header: attributes up to an empty name.
    while (at < bytes.size() && bytes[at] != '\0') {
      const auto name = exr_name(bytes, at, longest, where);
      if (!name) return;
      const auto type = exr_name(bytes, at + name->size() + 1, longest, where);
      if (!type) return;
      const std::size_t size_at = at + name->size() + type->size() + 2;
      if (size_at + 4 > bytes.size()) return;
      const auto size = static_cast<std::int32_t>(little_endian32(bytes, size_at));
      const std::size_t left = bytes.size() - size_at - 4;
      if (size < 0 || std::size_t(size) > left)
        throw core::InputError(where + ": EXR header attribute '" + printable(*name) + "' (type '" +
                               printable(*type) + "') at byte " + std::to_string(at) + " claims " +
                               std::to_string(size) + " bytes, but " + std::to_string(left) +
                               " bytes follow; the file is truncated or corrupt");
      check_exr_value(bytes.substr(size_at + 4, std::size_t(size)), at, *name, *type, longest,
                      where);
      at = size_at + 4 + std::size_t(size);
    }
    ++at;  // the empty name that ends the header
  }
}

}  // namespace

void check_image_container(std::string_view bytes, std::string_view format,
                           const std::string& where) {
  if (format == "png") check_png_chunks(bytes, where);
  if (format == "openexr") check_exr_attributes(bytes, where);
}

}  // namespace sightline::meshing
