#pragma once

#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bezier_curve.h"
#include "curves/knot_vector.h"

namespace sightline::curves {

// One polynomial (or rational) piece of a B-spline, as a Bezier curve over the
// parameter interval [start, end] of the B-spline.
template <glm::length_t N>
struct BezierPiece {
  double start;
  double end;
  BezierCurve<N> curve;
};

// A B-spline curve of order d (degree d-1) in N = 2 or 3 dimensions with n+1
// control points, polynomial or rational (NURBS):
//   C(u) = sum_k w_k p_k B_{k,d}(u) / sum_k w_k B_{k,d}(u),  u in the domain
//   [u_{d-1}, u_{n+1}] of its knot vector.
// A plain copyable value; every operation returns a new curve.
template <glm::length_t N>
class BSplineCurve {
 public:
  using Point = glm::vec<N, double>;
  using Homogeneous = glm::vec<N + 1, double>;

  // Throws core::InputError when the knot vector is for another number of control
  // points, or on non-finite points or weights that are not positive.
  BSplineCurve(std::vector<Point> points, KnotVector knots, std::vector<double> weights = {});

  const KnotVector& knots() const { return knots_; }
  int order() const { return knots_.order(); }
  int degree() const { return knots_.degree(); }
  std::span<const Point> points() const { return points_; }
  std::span<const double> weights() const { return weights_; }  // empty: polynomial
  bool is_rational() const { return !weights_.empty(); }
  std::pair<double, double> domain() const { return knots_.domain(); }

  // C(u) by de Boor's algorithm, in O(d^2). A u outside the domain extends the
  // first or last polynomial piece; callers that want the curve proper keep u
  // in the domain.
  Point evaluate(double u) const;

  // C(u) for every u in `us` into `out` (same size), in O(d^2) per point
  // whatever n is (the knot vector finds spans in O(1) for evenly spread knots).
  void evaluate(std::span<const double> us, std::span<Point> out) const;

  // C(u), C'(u), ..., C^(k)(u) from the derivatives of the blending functions
  // (and the quotient rule when rational). At a knot the derivatives are those
  // of the span to the right (of the last span at the end of the domain).
  std::vector<Point> derivatives(double u, int k) const;
  // The same into out[0..k] (out.size() == k+1), without allocating for
  // degree < 16 and k < 8.
  void derivatives(double u, std::span<Point> out) const;

  // The same curve with the knot u inserted `times` times (Boehm 1980). Throws
  // core::InputError if u lies outside the domain or the knot's multiplicity would
  // exceed the order.
  BSplineCurve insert_knot(double u, int times = 1) const;

  // The Bezier pieces of the curve over its domain, left to right, by knot
  // insertion until every knot of the domain has multiplicity d-1.
  std::vector<BezierPiece<N>> to_bezier() const;

  std::vector<Homogeneous> homogeneous_points() const;

 private:
  std::vector<Point> points_;
  KnotVector knots_;
  std::vector<double> weights_;
};

// The Bezier curve as a B-spline of order n+1 with knots {0^(n+1), 1^(n+1)}.
template <glm::length_t N>
BSplineCurve<N> to_bspline(const BezierCurve<N>& curve) {
  const int count = curve.degree() + 1;
  return BSplineCurve<N>({curve.points().begin(), curve.points().end()},
                         KnotVector::open(count, count),
                         {curve.weights().begin(), curve.weights().end()});
}

using BSplineCurve2 = BSplineCurve<2>;
using BSplineCurve3 = BSplineCurve<3>;

}  // namespace sightline::curves
