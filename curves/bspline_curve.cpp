// B-spline curves: de Boor's algorithm (de Boor 1972), derivatives from the
// blending functions' derivatives, Boehm's knot insertion (Boehm 1980) and
// Bezier extraction by repeated insertion (Piegl and Tiller, The NURBS Book,
// A3.1, A3.2, A5.1, A5.6).
#include "curves/bspline_curve.h"

#include <algorithm>
#include <cassert>
#include <string>

#include "core/input_error.h"
#include "curves/control_points.h"
#include "curves/cox_de_boor.h"
#include "curves/homogeneous.h"

namespace sightline::curves {

namespace {

// De Boor's algorithm on the d control points p[0..p] = P_{j-p..j} of span j.
// Step r (1..p) replaces p[k], k = p..r, by the lerp of p[k-1] and p[k] with
// alpha = (u - u_i) / (u_{i+p+1-r} - u_i), i = j-p+k; the result is p[p].
template <typename V>
V de_boor(std::span<const double> knots, int span, int p, double u, V* work) {
  for (int r = 1; r <= p; ++r) {
    for (int k = p; k >= r; --k) {
      const int i = span - p + k;
      const double alpha = (u - knots[i]) / (knots[i + p + 1 - r] - knots[i]);
      work[k] = (1.0 - alpha) * work[k - 1] + alpha * work[k];
    }
  }
  return work[p];
}

// Inserts u once into the knots and homogeneous control points of a curve of
// degree p, where u_k <= u <= u_{k+1} (Boehm): Q_i = P_i for i <= k-p,
// Q_i = (1-a_i) P_{i-1} + a_i P_i with a_i = (u-u_i)/(u_{i+p}-u_i) for
// k-p < i <= k, and Q_i = P_{i-1} beyond.
template <typename V>
void insert_once(std::vector<V>& points, std::vector<double>& knots, int p, int k, double u) {
  std::vector<V> q(points.size() + 1);
  for (int i = 0; i <= k - p; ++i) q[i] = points[i];
  for (int i = k - p + 1; i <= k; ++i) {
    const double a = (u - knots[i]) / (knots[i + p] - knots[i]);
    q[i] = (1.0 - a) * points[i - 1] + a * points[i];
  }
  for (std::size_t i = k + 1; i < q.size(); ++i) q[i] = points[i - 1];
  points = std::move(q);
  knots.insert(knots.begin() + k + 1, u);
}

// The span k with u_k <= u <= u_{k+1} and p <= k <= n, for insertion.
int insertion_span(std::span<const double> knots, int p, double u) {
  const int n = static_cast<int>(knots.size()) - p - 2;
  int k = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), u) - knots.begin()) - 1;
  return std::clamp(k, p, n);
}

}  // namespace

template <glm::length_t N>
BSplineCurve<N>::BSplineCurve(std::vector<Point> points, KnotVector knots,
                              std::vector<double> weights)
    : points_(std::move(points)), knots_(std::move(knots)), weights_(std::move(weights)) {
  check_control_points<N>(points_, weights_, 2);
  if (knots_.control_count() != static_cast<int>(points_.size())) {
    throw core::InputError("knots: the knot vector is for " +
                           std::to_string(knots_.control_count()) + " control points, but " +
                           std::to_string(points_.size()) + " are given");
  }
}

template <glm::length_t N>
auto BSplineCurve<N>::homogeneous_points() const -> std::vector<Homogeneous> {
  std::vector<Homogeneous> h(points_.size());
  for (std::size_t k = 0; k < points_.size(); ++k) {
    h[k] = to_homogeneous<N>(points_[k], weights_.empty() ? 1.0 : weights_[k]);
  }
  return h;
}

namespace {

template <glm::length_t N>
glm::vec<N, double> evaluate_in_span(std::span<const glm::vec<N, double>> points,
                                     std::span<const double> weights, std::span<const double> knots,
                                     int span, int p, double u) {
  constexpr int kStack = 24;
  const int first = span - p;
  if (weights.empty()) {
    glm::vec<N, double> stack[kStack];
    std::vector<glm::vec<N, double>> heap;
    glm::vec<N, double>* work = stack;
    if (p + 1 > kStack) {
      heap.resize(p + 1);
      work = heap.data();
    }
    std::copy_n(points.begin() + first, p + 1, work);
    return de_boor(knots, span, p, u, work);
  }
  glm::vec<N + 1, double> stack[kStack];
  std::vector<glm::vec<N + 1, double>> heap;
  glm::vec<N + 1, double>* work = stack;
  if (p + 1 > kStack) {
    heap.resize(p + 1);
    work = heap.data();
  }
  for (int k = 0; k <= p; ++k) work[k] = to_homogeneous<N>(points[first + k], weights[first + k]);
  return from_homogeneous<N + 1>(de_boor(knots, span, p, u, work));
}

}  // namespace

template <glm::length_t N>
auto BSplineCurve<N>::evaluate(double u) const -> Point {
  return evaluate_in_span<N>(points_, weights_, knots_.knots(), knots_.find_span(u), degree(), u);
}

template <glm::length_t N>
void BSplineCurve<N>::evaluate(std::span<const double> us, std::span<Point> out) const {
  assert(us.size() == out.size());
  // Evaluate into a local first: a store into `out` could alias the knot
  // vector's doubles, which would make the compiler reload them every point.
  for (std::size_t i = 0; i < us.size(); ++i) {
    const Point p = evaluate(us[i]);
    out[i] = p;
  }
}

template <glm::length_t N>
void BSplineCurve<N>::derivatives(double u, std::span<Point> out) const {
  assert(!out.empty());
  const int k = static_cast<int>(out.size()) - 1;
  const int p = degree();
  const int w = p + 1;
  const int span = knots_.find_span(u);
  constexpr int kStack = 128;
  double basis_stack[kStack];
  std::vector<double> basis_heap;
  std::span<double> basis(basis_stack, (k + 1) * w);
  if ((k + 1) * w > kStack) {
    basis_heap.resize((k + 1) * w);
    basis = basis_heap;
  }
  nonzero_basis_derivatives(knots_, span, u, k, basis);
  if (!is_rational()) {
    for (int r = 0; r <= k; ++r) {
      Point sum(0.0);
      if (r <= p) {
        for (int i = 0; i <= p; ++i) sum += basis[r * w + i] * points_[span - p + i];
      }
      out[r] = sum;
    }
    return;
  }
  constexpr int kDerivatives = 8;
  Homogeneous h_stack[kDerivatives];
  std::vector<Homogeneous> h_heap;
  std::span<Homogeneous> h(h_stack, k + 1);
  if (k + 1 > kDerivatives) {
    h_heap.resize(k + 1);
    h = h_heap;
  }
  for (int r = 0; r <= k; ++r) {
    h[r] = Homogeneous(0.0);
    for (int i = 0; i <= p; ++i) {
      const int index = span - p + i;
      h[r] += basis[r * w + i] * to_homogeneous<N>(points_[index], weights_[index]);
    }
  }
  rational_derivatives<N>(h, out);
}

template <glm::length_t N>
auto BSplineCurve<N>::derivatives(double u, int k) const -> std::vector<Point> {
  assert(k >= 0);
  std::vector<Point> result(k + 1);
  derivatives(u, result);
  return result;
}

template <glm::length_t N>
BSplineCurve<N> BSplineCurve<N>::insert_knot(double u, int times) const {
  const auto [start, end] = domain();
  if (!(u >= start && u <= end)) {
    throw core::InputError("knot insertion: u = " + core::format_number(u) +
                           " lies outside the domain [" + core::format_number(start) + ", " +
                           core::format_number(end) + "]");
  }
  if (knots_.multiplicity(u) + times > order()) {
    throw core::InputError(
        "knot insertion: inserting u = " + core::format_number(u) + " " + std::to_string(times) +
        " times would repeat it " + std::to_string(knots_.multiplicity(u) + times) +
        " times; a knot's multiplicity must not exceed the order d = " + std::to_string(order()));
  }
  auto h = homogeneous_points();
  std::vector<double> knots(knots_.knots().begin(), knots_.knots().end());
  for (int t = 0; t < times; ++t)
    insert_once(h, knots, degree(), insertion_span(knots, degree(), u), u);
  std::vector<Point> points(h.size());
  std::vector<double> weights;
  for (std::size_t i = 0; i < h.size(); ++i) points[i] = from_homogeneous<N + 1>(h[i]);
  if (is_rational()) {
    weights.resize(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) weights[i] = h[i][N];
  }
  const int count = static_cast<int>(points.size());
  return BSplineCurve(std::move(points), KnotVector::nonuniform(std::move(knots), count, order()),
                      std::move(weights));
}

template <glm::length_t N>
std::vector<BezierPiece<N>> BSplineCurve<N>::to_bezier() const {
  const int p = degree();
  const auto [start, end] = domain();
  auto h = homogeneous_points();
  std::vector<double> knots(knots_.knots().begin(), knots_.knots().end());
  // Step 1: raise every distinct knot of the domain to multiplicity p.
  std::vector<double> distinct;
  for (double u : knots) {
    if (u >= start && u <= end && (distinct.empty() || distinct.back() != u)) distinct.push_back(u);
  }
  for (double u : distinct) {
    const auto range = std::equal_range(knots.begin(), knots.end(), u);
    for (auto m = range.second - range.first; m < p; ++m) {
      insert_once(h, knots, p, insertion_span(knots, p, u), u);
    }
  }
  // Step 2: each non-empty span j of the domain is now a Bezier piece with the
  // control points j-p..j.
  std::vector<BezierPiece<N>> pieces;
  const int n = static_cast<int>(h.size()) - 1;
  for (int j = p; j <= n; ++j) {
    if (!(knots[j] < knots[j + 1]) || knots[j] < start || knots[j + 1] > end) continue;
    const std::span<const Homogeneous> piece(h.data() + j - p, p + 1);
    pieces.push_back(
        {knots[j], knots[j + 1], BezierCurve<N>::from_homogeneous_points(piece, is_rational())});
  }
  return pieces;
}

template class BSplineCurve<2>;
template class BSplineCurve<3>;

}  // namespace sightline::curves
