#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "curves/bezier_curve.h"
#include "curves/bspline_curve.h"

namespace sightline::curves {

template <glm::length_t N>
struct CurveSample {
  double u;
  glm::vec<N, double> point;
};

// `count` >= 2 samples at parameters evenly spaced over the curve's domain,
// both ends included.
template <glm::length_t N>
std::vector<CurveSample<N>> sample_uniform(const BSplineCurve<N>& curve, int count);
template <glm::length_t N>
std::vector<CurveSample<N>> sample_uniform(const BezierCurve<N>& curve, int count);

// Samples whose polyline is within `tolerance` (> 0, in the curve's units) of
// the curve, guaranteed, in both directions: every point of each piece of the
// curve lies within the tolerance of its chord and every point of the chord
// within the tolerance of the piece. Each Bezier piece is halved by de
// Casteljau until all its control points lie within the tolerance of the chord
// from its first to its last point; by the convex hull property the piece then
// does too. A tolerance below 1e-10 of the curve's largest coordinate (over
// all its control points) is raised to that, and pieces are never split below
// 2^-40 of their parameter length.
template <glm::length_t N>
std::vector<CurveSample<N>> sample_adaptive(const BSplineCurve<N>& curve, double tolerance);
template <glm::length_t N>
std::vector<CurveSample<N>> sample_adaptive(const BezierCurve<N>& curve, double tolerance);

// The largest distance from a control point of `curve` to the segment from its
// first to its last control point: a bound on how far the curve strays from
// that chord.
template <glm::length_t N>
double chord_deviation_bound(const BezierCurve<N>& curve);

}  // namespace sightline::curves
