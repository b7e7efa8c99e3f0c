#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace sightline::core {

// Writes an output file so that a failed run never leaves a half-written file
// nor destroys an older one: `write` fills a temporary file created beside
// `path` (same directory, so the final rename is atomic), which is renamed to
// `path` only when `write` returns. If `write` throws, the temporary file is
// removed and the exception passes on. Throws core::InputError naming the
// path when the directory cannot hold the file or the rename fails.
void atomic_write(const std::filesystem::path& path,
                  const std::function<void(const std::filesystem::path& temporary)>& write);

// atomic_write of a text (or binary) string.
void atomic_write_text(const std::filesystem::path& path, std::string_view contents);

}  // namespace sightline::core
