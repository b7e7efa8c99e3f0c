#include "meshing/input_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "curves/input_error.h"

namespace sightline::meshing {

std::string read_input_file(const std::filesystem::path& path, std::string_view kind) {
  std::error_code error;
  const bool directory = std::filesystem::is_directory(path, error);
  std::ifstream in(path, std::ios::binary);
  if (!in || directory) {
    throw curves::InputError(path.string() + ": cannot read the " + std::string(kind) + " file");
  }
  const auto size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxInputBytes) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.1f GiB", static_cast<double>(size) / (1 << 30));
    throw curves::InputError(path.string() + ": " + buffer +
                             " exceeds the 2 GiB limit for an input file");
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace sightline::meshing
