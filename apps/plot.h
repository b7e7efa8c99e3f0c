#pragma once

#include "scene/curve_file.h"
#include "visibility/curve_plot.h"

namespace sightline::apps {

// What the plot shows of a curve-file entry: the curve and its control points,
// or, for the interpolating types, the data points it passes through; drawn
// by the coordinates `axes` picks.
visibility::PlotCurve to_plot_curve(const scene::CurveEntry& entry, visibility::PlotAxes axes);

}  // namespace sightline::apps
