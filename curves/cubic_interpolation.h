#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bspline_curve.h"

namespace sightline::curves {

enum class Parametrization { uniform, chord_length, centripetal };

// The global C2 cubic B-spline through points q_0..q_m (m >= 1), clamped at
// both ends (Piegl and Tiller, The NURBS Book, sec. 9.2.1): parameters t_k by
// the chosen parametrization on [0, 1], knots by averaging, and the banded
// system sum_i B_{i,4}(t_k) p_i = q_k solved for the control points, so that
// C(t_k) = q_k. With fewer than 4 points the degree drops to m (a line, a
// parabola). parameters(), if given, receives the t_k. Throws core::InputError on
// non-finite coordinates or two equal consecutive points.
template <glm::length_t N>
BSplineCurve<N> interpolate_cubic(std::span<const glm::vec<N, double>> points,
                                  Parametrization parametrization = Parametrization::chord_length,
                                  std::vector<double>* parameters = nullptr);

}  // namespace sightline::curves
