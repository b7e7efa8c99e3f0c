#include "core/atomic_write.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "core/input_error.h"

namespace sightline::core {

using core::InputError;

void atomic_write(const std::filesystem::path& path,
                  const std::function<void(const std::filesystem::path& temporary)>& write) {
  if (path.empty()) throw InputError("output path is empty");
  if (std::filesystem::is_directory(path)) {
    throw InputError(path.string() + ": cannot write the output: it is a directory");
  }
  const std::filesystem::path directory =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string pattern = (directory / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(pattern.data());
  if (fd < 0) {
    throw InputError(path.string() + ": cannot write the output in '" + directory.string() +
                     "': " + std::strerror(errno));
  }
  close(fd);
  const std::filesystem::path temporary = pattern;
  try {
    write(temporary);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  // mkstemp makes the file private (0600); give it the usual permissions.
  std::filesystem::permissions(
      temporary,
      std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
          std::filesystem::perms::group_read | std::filesystem::perms::others_read,
      error);
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(path.string() + ": cannot write the output: " + error.message());
  }
}

void atomic_write_text(const std::filesystem::path& path, std::string_view contents) {
  atomic_write(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) throw InputError(path.string() + ": cannot write the output: write failed");
  });
}

}  // namespace sightline::core
