// Global closest point on a curve (Schneider, "Solving the nearest-point-on-
// curve problem", Graphics Gems 1990, extended to rational curves). Steps:
// 1. split into Bezier pieces, nearest bounding box first; 2. skip a piece whose
// control points' box is farther than the best distance found (the piece lies
// in their convex hull, inside the box); 3. form the stationary-point
// polynomial of the piece in Bernstein form; 4. its roots in [0, 1] and the two
// ends are the candidates; keep the nearest.
#include "curves/closest_point.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "curves/bernstein.h"
#include "curves/bernstein_roots.h"

namespace sightline::curves {

namespace {

template <glm::length_t N>
double box_distance(const BezierCurve<N>& piece, const glm::vec<N, double>& q) {
  glm::vec<N, double> lo = piece.points()[0], hi = lo;
  for (const auto& p : piece.points()) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(q - glm::clamp(q, lo, hi));
}

// Step 3: the coefficients of g(t) = (A'w - A w') . (A - q w) (degree 3n-1), or
// of C' . (C - q) (degree 2n-1) when the piece is polynomial.
template <glm::length_t N>
std::vector<double> stationary_polynomial(const BezierCurve<N>& piece,
                                          const glm::vec<N, double>& q) {
  const int n = piece.degree();
  const auto h = piece.homogeneous_points();
  auto component = [&](int c) {
    std::vector<double> values(n + 1);
    for (int k = 0; k <= n; ++k) values[k] = h[k][c];
    return values;
  };
  auto derivative = [&](const std::vector<double>& values) {
    std::vector<double> d(n);
    for (int k = 0; k < n; ++k) d[k] = n * (values[k + 1] - values[k]);
    return d;
  };
  std::vector<double> g;
  auto accumulate = [&](const std::vector<double>& term) {
    if (g.empty()) g.assign(term.size(), 0.0);
    for (std::size_t k = 0; k < term.size(); ++k) g[k] += term[k];
  };
  if (!piece.is_rational()) {
    for (int c = 0; c < N; ++c) {
      std::vector<double> offset = component(c);
      for (double& v : offset) v -= q[c];
      accumulate(bernstein_multiply(derivative(component(c)), offset));
    }
    return g;
  }
  const std::vector<double> w = component(N);
  const std::vector<double> dw = derivative(w);
  for (int c = 0; c < N; ++c) {
    const std::vector<double> a = component(c);
    std::vector<double> tangent = bernstein_multiply(derivative(a), w);
    const std::vector<double> other = bernstein_multiply(a, dw);
    for (std::size_t k = 0; k < tangent.size(); ++k) tangent[k] -= other[k];
    std::vector<double> offset(n + 1);
    for (int k = 0; k <= n; ++k) offset[k] = a[k] - q[c] * w[k];
    accumulate(bernstein_multiply(tangent, offset));
  }
  return g;
}

template <glm::length_t N>
void search_piece(const BezierCurve<N>& piece, double start, double end,
                  const glm::vec<N, double>& q, ClosestPoint<N>& best) {
  if (box_distance(piece, q) > best.distance) return;  // Step 2
  std::vector<double> candidates{0.0, 1.0};
  if (piece.degree() >= 1) {
    const auto roots = bernstein_roots(stationary_polynomial(piece, q));  // Step 4
    candidates.insert(candidates.end(), roots.begin(), roots.end());
  }
  std::sort(candidates.begin(), candidates.end());
  for (double t : candidates) {
    const auto point = piece.evaluate(t);
    const double distance = glm::length(point - q);
    if (distance < best.distance) best = {start + (end - start) * t, point, distance};
  }
}

}  // namespace

template <glm::length_t N>
ClosestPoint<N> closest_point(const BezierCurve<N>& curve, const glm::vec<N, double>& q) {
  ClosestPoint<N> best{0.0, curve.points().front(), std::numeric_limits<double>::infinity()};
  search_piece(curve, 0.0, 1.0, q, best);
  return best;
}

template <glm::length_t N>
ClosestPoint<N> closest_point(const BSplineCurve<N>& curve, const glm::vec<N, double>& q) {
  auto pieces = curve.to_bezier();  // Step 1
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    order.push_back({box_distance(pieces[i].curve, q), i});
  std::stable_sort(order.begin(), order.end());
  ClosestPoint<N> best{curve.domain().first, curve.points().front(),
                       std::numeric_limits<double>::infinity()};
  for (const auto& [bound, i] : order) {
    if (bound > best.distance) break;
    ClosestPoint<N> candidate = best;
    search_piece(pieces[i].curve, pieces[i].start, pieces[i].end, q, candidate);
    if (candidate.distance < best.distance ||
        (candidate.distance == best.distance && candidate.u < best.u)) {
      best = candidate;
    }
  }
  return best;
}

template ClosestPoint<2> closest_point(const BezierCurve<2>&, const glm::dvec2&);
template ClosestPoint<3> closest_point(const BezierCurve<3>&, const glm::dvec3&);
template ClosestPoint<2> closest_point(const BSplineCurve<2>&, const glm::dvec2&);
template ClosestPoint<3> closest_point(const BSplineCurve<3>&, const glm::dvec3&);

}  // namespace sightline::curves
