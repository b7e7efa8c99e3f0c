#include "visibility/figure_file.h"

#include <string>

#include "core/atomic_write.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "visibility/figure_png.h"
#include "visibility/svg_writer.h"

namespace sightline::visibility {

void check_figure_path(const std::filesystem::path& path) {
  const std::string ext = core::lower_extension(path);
  if (ext != ".svg" && ext != ".png") {
    throw core::InputError(path.string() + ": unknown output format '" + ext +
                           "'; the output must end in .svg or .png");
  }
}

void write_figure(const Figure& figure, const std::filesystem::path& path, double png_scale) {
  check_figure_path(path);
  if (core::lower_extension(path) == ".svg") {
    core::atomic_write_text(path, to_svg(figure));
  } else {
    write_png(figure, path, png_scale);
  }
}

}  // namespace sightline::visibility
