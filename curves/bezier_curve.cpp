// Bezier curves: de Casteljau evaluation, derivatives from the de Casteljau
// pyramid, the hodograph, subdivision and degree elevation (Farin, Curves and
// Surfaces for CAGD, ch. 4-6; Piegl and Tiller, The NURBS Book, ch. 1).
#include "curves/bezier_curve.h"

#include <cassert>

#include "curves/bernstein.h"
#include "curves/control_points.h"
#include "curves/homogeneous.h"

namespace sightline::curves {

template <glm::length_t N>
BezierCurve<N>::BezierCurve(std::vector<Point> points, std::vector<double> weights)
    : points_(std::move(points)), weights_(std::move(weights)) {
  check_control_points<N>(points_, weights_, 1);
}

template <glm::length_t N>
auto BezierCurve<N>::homogeneous_points() const -> std::vector<Homogeneous> {
  std::vector<Homogeneous> h(points_.size());
  for (std::size_t k = 0; k < points_.size(); ++k) {
    h[k] = to_homogeneous<N>(points_[k], weights_.empty() ? 1.0 : weights_[k]);
  }
  return h;
}

template <glm::length_t N>
BezierCurve<N> BezierCurve<N>::from_homogeneous_points(std::span<const Homogeneous> h,
                                                       bool rational) {
  std::vector<Point> points(h.size());
  std::vector<double> weights;
  if (rational) weights.resize(h.size());
  for (std::size_t k = 0; k < h.size(); ++k) {
    points[k] = from_homogeneous<N + 1>(h[k]);
    if (rational) weights[k] = h[k][N];
  }
  return BezierCurve(std::move(points), std::move(weights));
}

template <glm::length_t N>
auto BezierCurve<N>::evaluate(double u) const -> Point {
  if (!is_rational()) return de_casteljau<Point>(points_, u);
  const auto h = homogeneous_points();
  return from_homogeneous<N + 1>(de_casteljau<Homogeneous>(h, u));
}

namespace {

// Derivatives 0..k at u of the polynomial Bezier curve with control points
// `points`. Step 1: run de Casteljau and keep every level of the pyramid.
// Step 2: the j-th derivative is n!/(n-j)! times the j-th forward difference of
// the j+1 points of level n-j.
template <typename V>
std::vector<V> pyramid_derivatives(std::span<const V> points, double u, int k) {
  const int n = static_cast<int>(points.size()) - 1;
  std::vector<V> result(k + 1, V(0.0));
  // Step 1: levels[r] holds the n+1-r points of level r.
  std::vector<std::vector<V>> levels(n + 1);
  levels[0].assign(points.begin(), points.end());
  for (int r = 1; r <= n; ++r) {
    levels[r].resize(n + 1 - r);
    for (int i = 0; i <= n - r; ++i) {
      levels[r][i] = (1.0 - u) * levels[r - 1][i] + u * levels[r - 1][i + 1];
    }
  }
  // Step 2.
  double falling = 1.0;  // n (n-1) ... (n-j+1)
  for (int j = 0; j <= std::min(k, n); ++j) {
    std::vector<V> diff = levels[n - j];
    for (int d = 0; d < j; ++d) {
      for (int i = 0; i + 1 < static_cast<int>(diff.size()) - d; ++i)
        diff[i] = diff[i + 1] - diff[i];
    }
    result[j] = falling * diff[0];
    falling *= n - j;
  }
  return result;
}

}  // namespace

template <glm::length_t N>
auto BezierCurve<N>::derivatives(double u, int k) const -> std::vector<Point> {
  assert(k >= 0);
  if (!is_rational()) return pyramid_derivatives<Point>(points_, u, k);
  const auto h = homogeneous_points();
  const auto hd = pyramid_derivatives<Homogeneous>(h, u, k);
  return rational_derivatives<N>(hd);
}

template <glm::length_t N>
BezierCurve<N> BezierCurve<N>::hodograph() const {
  assert(!is_rational() && degree() >= 1);
  const int n = degree();
  std::vector<Point> q(n);
  for (int k = 0; k < n; ++k) q[k] = static_cast<double>(n) * (points_[k + 1] - points_[k]);
  return BezierCurve(std::move(q));
}

template <glm::length_t N>
std::pair<BezierCurve<N>, BezierCurve<N>> BezierCurve<N>::subdivide(double u) const {
  // The left curve's control points are the first points of each pyramid
  // level, the right curve's the last ones, in reverse.
  auto work = homogeneous_points();
  const std::size_t count = work.size();
  std::vector<Homogeneous> left(count), right(count);
  for (std::size_t level = 0; level < count; ++level) {
    left[level] = work[0];
    right[count - 1 - level] = work[count - 1 - level];
    for (std::size_t i = 0; i + 1 < count - level; ++i) {
      work[i] = (1.0 - u) * work[i] + u * work[i + 1];
    }
  }
  return {from_homogeneous_points(left, is_rational()),
          from_homogeneous_points(right, is_rational())};
}

template <glm::length_t N>
BezierCurve<N> BezierCurve<N>::elevate_degree() const {
  const auto h = homogeneous_points();
  const int n = degree();
  std::vector<Homogeneous> q(n + 2);
  q[0] = h[0];
  q[n + 1] = h[n];
  for (int k = 1; k <= n; ++k) {
    const double a = static_cast<double>(k) / (n + 1);
    q[k] = a * h[k - 1] + (1.0 - a) * h[k];
  }
  return from_homogeneous_points(q, is_rational());
}

template class BezierCurve<2>;
template class BezierCurve<3>;

}  // namespace sightline::curves
