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

// An input file's bytes as read_input_file gives them, without copying a
// regular file: it is mapped into memory (read-only, its pages read ahead at
// once), and anything else (a pipe, a device) is read. Move-only; the bytes
// live as long as it does.
class InputBytes {
 public:
  InputBytes() = default;
  explicit InputBytes(std::string text) : text_(std::move(text)) {}
  InputBytes(InputBytes&& other) noexcept { *this = std::move(other); }
  InputBytes& operator=(InputBytes&& other) noexcept;
  InputBytes(const InputBytes&) = delete;
  InputBytes& operator=(const InputBytes&) = delete;
  ~InputBytes();

  std::string_view view() const { return map_ ? std::string_view(map_, size_) : text_; }

 private:
  friend InputBytes map_input_file(const std::filesystem::path& path, std::string_view kind);
  const char* map_ = nullptr;
  std::size_t size_ = 0;
  std::string text_;
};

// The bytes of an input file, mapped where it can be; the checks and messages
// of read_input_file.
InputBytes map_input_file(const std::filesystem::path& path, std::string_view kind);

// ASCII white space as the "C" locale's isspace defines it (space, \t, \n,
// \v, \f, \r), inline: the text readers call it once per character.
constexpr bool is_space(char c) {
  return c == ' ' || (c >= '\t' && c <= '\r');
}

// The path's extension in lower case, with its dot (".obj"), or "" for none:
// how every reader and writer picks a file format.
std::string lower_extension(const std::filesystem::path& path);

}  // namespace sightline::core
