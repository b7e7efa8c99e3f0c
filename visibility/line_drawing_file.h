#pragma once

#include <filesystem>

#include "visibility/chain_polylines.h"
#include "visibility/hidden_line_svg.h"
#include "visibility/line_drawing.h"

namespace sightline::visibility {

struct LineOutputOptions {
  double halo = 0.0;  // pixels; > 0 interrupts lines where they pass behind others
  ChainOptions chain;
  HiddenLineSvgOptions svg;
  double png_scale = 1.0;  // PNG pixels per image pixel
};

struct LineOutputReport {
  ChainReport visible, hidden;
};

// Writes a hidden-line drawing through core::atomic_write: haloed (if asked),
// chained into plotter-ready polylines, as layered SVG or as PNG, chosen by
// the extension (.svg, .png, any case). Throws core::InputError on another
// extension or when the file cannot be written.
LineOutputReport write_line_drawing(const LineDrawing& drawing, const std::filesystem::path& path,
                                    const LineOutputOptions& options = {});

}  // namespace sightline::visibility
