#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bezier_curve.h"
#include "curves/bezier_patch.h"
#include "curves/bspline_curve.h"
#include "curves/bspline_surface.h"
#include "curves/continuity.h"
#include "curves/knot_vector.h"
#include "visibility/figure.h"

namespace sightline::visibility {

// A joint of a curve drawn on the plot: where it is and how smooth.
struct PlotJoint {
  glm::dvec2 point;
  curves::JointContinuity continuity;
};

// What a plot shows of one curve, in the plane of its x and y coordinates (a
// 3D curve is drawn by its x, y).
struct PlotCurve {
  std::string name;
  std::vector<glm::dvec2> polyline;  // the curve, adaptively sampled
  // Further polylines drawn in the curve's colour, thinner (the iso-parameter
  // lines of a surface, say).
  std::vector<std::vector<glm::dvec2>> extra_polylines;
  std::vector<glm::dvec2> points;       // control points, or the data points it interpolates
  bool interpolates = false;            // `points` are data points on the curve
  std::vector<glm::dvec2> knot_points;  // C(u) at each distinct knot of the domain
  std::vector<PlotJoint> joints;        // at the knots inside a B-spline's domain
  // C, C', C'' at the start and at the end of the curve (z = 0 in 2D), for
  // the joint with the curve drawn before or after it.
  std::array<glm::dvec3, 3> start{}, end{};
  // The blending functions: a B-spline's knot vector, or none for a Bezier
  // curve of degree `bezier_degree`.
  std::optional<curves::KnotVector> knots;
  int bezier_degree = 0;
};

// The two coordinates a plot shows as its x and y: a view from the top (xy),
// the front (xz) or the side (yz). A 2D curve's points are (x, y, 0).
enum class PlotAxes { xy, xz, yz };

// A PlotCurve of a curve, drawn by the coordinates `axes` picks, sampled to
// `tolerance` (in the curve's units; 0 chooses 1e-4 of its control points'
// extent).
template <glm::length_t N>
PlotCurve plot_curve(const curves::BezierCurve<N>& curve, std::string name,
                     PlotAxes axes = PlotAxes::xy, double tolerance = 0.0);
template <glm::length_t N>
PlotCurve plot_curve(const curves::BSplineCurve<N>& curve, std::string name,
                     PlotAxes axes = PlotAxes::xy, double tolerance = 0.0);

// Adds a surface's iso-parameter lines to `plot.extra_polylines`: `lines` + 1
// evenly spaced lines in each parameter direction of its domain, borders
// included (lines >= 1), drawn by the coordinates `axes` picks and each
// sampled to 1e-4 of its control points' extent.
void add_iso_lines(PlotCurve& plot, const curves::BezierPatch& patch, PlotAxes axes, int lines = 4);
void add_iso_lines(PlotCurve& plot, const curves::BSplineSurface& surface, PlotAxes axes,
                   int lines = 4);

struct PlotOptions {
  std::string title = "Curves";
  bool control_polygon = true;
  bool convex_hull = true;
  bool knots = true;
  bool basis = false;   // add a panel of each curve's blending functions
  bool levels = false;  // with basis: every level B_{k,1} .. B_{k,d} of the recursion
  // Mark the continuity of every joint (C0, C1, C2, and G1 or G2 where the
  // geometric continuity is higher): at the knots inside each B-spline, and
  // where a curve starts at the end of the curve before it.
  bool joints = false;
  double width = 860.0;  // pixels
  std::string x_label = "x";
  std::string y_label = "y";
};

// The plot as a figure: a panel with the curves (equal scales on both axes,
// ticks, grid, legend), their control polygons, convex hulls and knots, and on
// request joints and panels of blending functions over the whole knot range with the
// domain shaded.
Figure plot_curves(std::span<const PlotCurve> curves, const PlotOptions& options = {});

}  // namespace sightline::visibility
