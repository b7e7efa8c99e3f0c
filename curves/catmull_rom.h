#pragma once

#include <span>

#include <glm/glm.hpp>

#include "curves/bspline_curve.h"

namespace sightline::curves {

// The uniform Catmull-Rom spline through points q_0..q_m (m >= 1): the C1
// piecewise cubic Hermite curve with the tangent (q_{i+1} - q_{i-1}) / 2 at
// each interior point and q_1 - q_0, q_m - q_{m-1} at the ends (Catmull and
// Rom 1974). Segment i runs over u in [i, i+1] from q_i to q_{i+1}, so
// C(i) = q_i. Returned as an order-4 B-spline with triple interior knots
// (each segment's Bezier points b_0 = q_i, b_1 = q_i + m_i/3,
// b_2 = q_{i+1} - m_{i+1}/3, b_3 = q_{i+1}). Throws core::InputError on fewer than 2
// points or non-finite coordinates.
template <glm::length_t N>
BSplineCurve<N> catmull_rom(std::span<const glm::vec<N, double>> points);

}  // namespace sightline::curves
