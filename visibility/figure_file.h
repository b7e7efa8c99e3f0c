#pragma once

#include <filesystem>

#include "visibility/figure.h"

namespace sightline::visibility {

// Writes the figure as SVG or PNG, chosen by the extension of `path` (.svg,
// .png; any case), through core::atomic_write. `png_scale` is the PNG's device
// pixels per figure pixel. Throws core::InputError on another extension or
// when the file cannot be written.
void write_figure(const Figure& figure, const std::filesystem::path& path, double png_scale = 1.0);

// Throws core::InputError unless `path` ends in .svg or .png.
void check_figure_path(const std::filesystem::path& path);

}  // namespace sightline::visibility
