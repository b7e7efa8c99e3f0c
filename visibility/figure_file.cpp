#include "visibility/figure_file.h"

#include <string>

#include "curves/input_error.h"
#include "meshing/atomic_write.h"
#include "meshing/input_file.h"
#include "visibility/figure_png.h"
#include "visibility/svg_writer.h"

namespace sightline::visibility {

void check_figure_path(const std::filesystem::path& path) {
  const std::string ext = meshing::lower_extension(path);
  if (ext != ".svg" && ext != ".png") {
    throw curves::InputError(path.string() + ": unknown output format '" + ext +
                             "'; the output must end in .svg or .png");
  }
}

void write_figure(const Figure& figure, const std::filesystem::path& path, double png_scale) {
  check_figure_path(path);
  if (meshing::lower_extension(path) == ".svg") {
    meshing::atomic_write_text(path, to_svg(figure));
  } else {
    write_png(figure, path, png_scale);
  }
}

}  // namespace sightline::visibility
