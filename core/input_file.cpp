#include "core/input_file.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <utility>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/input_error.h"

namespace sightline::core {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string read_input_file(const std::filesystem::path& path, std::string_view kind) {
  std::error_code error;
  const auto cannot_read = [&](const std::string& why) {
    return core::InputError(path.string() + ": cannot read the " + std::string(kind) +
                            " file: " + why);
  };
  if (std::filesystem::is_directory(path, error)) throw cannot_read("it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw cannot_read(errno != 0 ? std::strerror(errno) : "it cannot be opened");
  const auto size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxInputBytes) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.1f GiB", static_cast<double>(size) / (1 << 30));
    throw core::InputError(path.string() + ": " + buffer +
                           " exceeds the 2 GiB limit for an input file");
  }
  std::string bytes;
  if (!error && std::filesystem::is_regular_file(path, error)) {
    // A regular file: one read of its size (it may shrink meanwhile).
    bytes.resize(static_cast<std::size_t>(size));
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    if (in.peek() == std::char_traits<char>::eof()) return bytes;
  }
  // Anything else (a pipe, a device, a file that grew): in chunks, up to the
  // limit, refused before a chunk would pass it (so /dev/zero costs 2 GiB, not 4).
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    const auto n = static_cast<std::size_t>(in.gcount());
    if (bytes.size() + n > kMaxInputBytes)
      throw core::InputError(path.string() + ": more than the 2 GiB limit for an input file");
    bytes.append(chunk, n);
  }
  return bytes;
}

InputBytes& InputBytes::operator=(InputBytes&& other) noexcept {
  if (this != &other) {
    if (map_) munmap(const_cast<char*>(map_), size_);
    map_ = std::exchange(other.map_, nullptr);
    size_ = std::exchange(other.size_, 0);
    text_ = std::move(other.text_);
  }
  return *this;
}

InputBytes::~InputBytes() {
  if (map_) munmap(const_cast<char*>(map_), size_);
}

InputBytes map_input_file(const std::filesystem::path& path, std::string_view kind) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat info {};
  const bool mappable = fd >= 0 && fstat(fd, &info) == 0 && S_ISREG(info.st_mode) &&
                        info.st_size > 0 &&
                        static_cast<std::uintmax_t>(info.st_size) <= kMaxInputBytes;
  InputBytes bytes;
  if (mappable) {
    const auto size = static_cast<std::size_t>(info.st_size);
    void* map = mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (map != MAP_FAILED) {
      madvise(map, size, MADV_SEQUENTIAL);
      bytes.map_ = static_cast<const char*>(map);
      bytes.size_ = size;
    }
  }
  if (fd >= 0) close(fd);
  if (bytes.map_) return bytes;
  // Not mappable (or too big, or missing: the messages are read_input_file's).
  return InputBytes(read_input_file(path, kind));
}

}  // namespace sightline::core
