#pragma once

#include <filesystem>

#include "visibility/figure.h"

namespace sightline::visibility {

// Rasterizes the figure with Cairo (antialiased) at `scale` device pixels per
// figure pixel and writes it as an 8-bit RGBA PNG through core::atomic_write.
// Throws core::InputError when the file cannot be written.
void write_png(const Figure& figure, const std::filesystem::path& path, double scale = 1.0);

}  // namespace sightline::visibility
