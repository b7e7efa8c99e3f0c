#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bezier_curve.h"
#include "curves/bspline_curve.h"
#include "curves/knot_vector.h"
#include "visibility/figure.h"

namespace sightline::visibility {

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
  // The blending functions: a B-spline's knot vector, or none for a Bezier
  // curve of degree `bezier_degree`.
  std::optional<curves::KnotVector> knots;
  int bezier_degree = 0;
};

// A PlotCurve of a curve, sampled to `tolerance` (in the curve's units; 0
// chooses 1e-4 of its control points' extent).
template <glm::length_t N>
PlotCurve plot_curve(const curves::BezierCurve<N>& curve, std::string name, double tolerance = 0.0);
template <glm::length_t N>
PlotCurve plot_curve(const curves::BSplineCurve<N>& curve, std::string name,
                     double tolerance = 0.0);

struct PlotOptions {
  std::string title = "Curves";
  bool control_polygon = true;
  bool convex_hull = true;
  bool knots = true;
  bool basis = false;    // add a panel of each curve's blending functions
  bool levels = false;   // with basis: every level B_{k,1} .. B_{k,d} of the recursion
  double width = 860.0;  // pixels
  std::string x_label = "x";
  std::string y_label = "y";
};

// The plot as a figure: a panel with the curves (equal scales on both axes,
// ticks, grid, legend), their control polygons, convex hulls and knots, and on
// request panels of blending functions over the whole knot range with the
// domain shaded.
Figure plot_curves(std::span<const PlotCurve> curves, const PlotOptions& options = {});

}  // namespace sightline::visibility
