#include "visibility/line_drawing_file.h"

#include "core/atomic_write.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "visibility/figure_file.h"
#include "visibility/figure_png.h"
#include "visibility/haloed_lines.h"

namespace sightline::visibility {

LineOutputReport write_line_drawing(const LineDrawing& drawing, const std::filesystem::path& path,
                                    const LineOutputOptions& options) {
  check_figure_path(path);
  LineOutputReport report;
  const auto visible = options.halo > 0.0
                           ? chain_polylines(haloed_lines(drawing.visible, options.halo),
                                             options.chain, &report.visible)
                           : chain_polylines(drawing.visible, options.chain, &report.visible);
  const auto hidden = chain_polylines(drawing.hidden, options.chain, &report.hidden);
  if (core::lower_extension(path) == ".svg") {
    core::atomic_write_text(path, hidden_line_svg(drawing.width, drawing.height, visible, hidden,
                                                  options.svg, drawing.layers));
  } else {
    write_png(hidden_line_figure(drawing.width, drawing.height, visible, hidden,
                                 options.svg.stroke_width),
              path, options.png_scale);
  }
  return report;
}

}  // namespace sightline::visibility
