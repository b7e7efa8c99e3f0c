#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace sightline::core {

// The largest input file sightline reads: inputs are read whole, so this bounds
// the memory a file can claim before any of it is parsed.
constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{2} << 30;  // 2 GiB

// The bytes of an input file. Throws core::InputError naming the path when
// it cannot be read, is a directory, or exceeds kMaxInputBytes ("mesh.obj:
// 3.1 GiB exceeds the 2 GiB limit for an input file"). `kind` names the file
// in messages ("mesh", "curve", "surface", "Bezier patch").
std::string read_input_file(const std::filesystem::path& path, std::string_view kind);

// ASCII white space as the "C" locale's isspace defines it (space, \t, \n,
// \v, \f, \r), inline: the text readers call it once per character.
constexpr bool is_space(char c) {
  return c == ' ' || (c >= '\t' && c <= '\r');
}

// The path's extension in lower case, with its dot (".obj"), or "" for none:
// how every reader and writer picks a file format.
std::string lower_extension(const std::filesystem::path& path);

}  // namespace sightline::core
