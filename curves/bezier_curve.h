#pragma once

#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace sightline::curves {

// A Bezier curve of any degree n in N = 2 or 3 dimensions, polynomial or
// rational: C(u) = sum_k w_k p_k BEZ_{k,n}(u) / sum_k w_k BEZ_{k,n}(u) for u in
// [0, 1]. A plain copyable value; every operation returns a new curve.
template <glm::length_t N>
class BezierCurve {
 public:
  using Point = glm::vec<N, double>;
  using Homogeneous = glm::vec<N + 1, double>;

  // n+1 >= 1 control points p_0..p_n and either no weights (polynomial) or one
  // positive weight per point (rational). Throws core::InputError on non-finite
  // coordinates, a weight count that differs from the point count, or a
  // weight that is not positive.
  explicit BezierCurve(std::vector<Point> points, std::vector<double> weights = {});

  int degree() const { return static_cast<int>(points_.size()) - 1; }
  std::span<const Point> points() const { return points_; }
  // Empty for a polynomial curve.
  std::span<const double> weights() const { return weights_; }
  bool is_rational() const { return !weights_.empty(); }

  // C(u) by de Casteljau's algorithm (in homogeneous space when rational). Any
  // real u is accepted; the curve proper is u in [0, 1].
  Point evaluate(double u) const;

  // C(u), C'(u), ..., C^(k)(u): k+1 values, derivatives with respect to u, from
  // one de Casteljau pyramid (forward differences of its levels), with the
  // quotient rule for rational curves. k >= 0; derivatives above the degree of
  // a polynomial curve are zero.
  std::vector<Point> derivatives(double u, int k) const;

  // The hodograph: the Bezier curve of degree n-1 that is C'(u), with control
  // points n (p_{k+1} - p_k). Polynomial curves of degree >= 1 only (a rational
  // curve's derivative is not a Bezier curve of its kind); asserts otherwise.
  BezierCurve hodograph() const;

  // The two curves C restricted to [0, u] and [u, 1], each reparametrized to
  // [0, 1], by de Casteljau; for 0 < u < 1 they join at C(u).
  std::pair<BezierCurve, BezierCurve> subdivide(double u) const;

  // The same curve written with degree n+1:
  // q_k = k/(n+1) p_{k-1} + (1 - k/(n+1)) p_k (in homogeneous space if rational).
  BezierCurve elevate_degree() const;

  // Control points in homogeneous form (w p, w); weight 1 for polynomial curves.
  std::vector<Homogeneous> homogeneous_points() const;
  // The curve whose homogeneous control points are `h`: rational with the
  // weights h[k][N] if `rational`, else polynomial with the points h[k] / h[k][N].
  static BezierCurve from_homogeneous_points(std::span<const Homogeneous> h, bool rational);

 private:
  std::vector<Point> points_;
  std::vector<double> weights_;
};

using BezierCurve2 = BezierCurve<2>;
using BezierCurve3 = BezierCurve<3>;

// De Casteljau's algorithm on any vector type: the point at u of the Bezier
// curve with control points `points` (at least one), in O(n^2) lerps.
template <typename V>
V de_casteljau(std::span<const V> points, double u) {
  constexpr std::size_t kStack = 24;
  V stack[kStack];
  std::vector<V> heap;
  V* work = stack;
  if (points.size() > kStack) {
    heap.assign(points.begin(), points.end());
    work = heap.data();
  } else {
    std::copy(points.begin(), points.end(), stack);
  }
  const double v = 1.0 - u;
  for (std::size_t level = points.size() - 1; level > 0; --level) {
    for (std::size_t i = 0; i < level; ++i) work[i] = v * work[i] + u * work[i + 1];
  }
  return work[0];
}

}  // namespace sightline::curves
