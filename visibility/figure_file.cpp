#include "visibility/figure_file.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "curves/input_error.h"
#include "meshing/atomic_write.h"
#include "visibility/figure_png.h"
#include "visibility/svg_writer.h"

namespace sightline::visibility {

namespace {

std::string extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

void check_figure_path(const std::filesystem::path& path) {
  const std::string ext = extension(path);
  if (ext != ".svg" && ext != ".png") {
    throw curves::InputError(path.string() + ": unknown output format '" + ext +
                             "'; the output must end in .svg or .png");
  }
}

void write_figure(const Figure& figure, const std::filesystem::path& path, double png_scale) {
  check_figure_path(path);
  if (extension(path) == ".svg") {
    meshing::atomic_write_text(path, to_svg(figure));
  } else {
    write_png(figure, path, png_scale);
  }
}

}  // namespace sightline::visibility
