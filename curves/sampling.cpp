// Curve sampling: uniform in the parameter, and adaptive flattening by
// recursive de Casteljau subdivision with the convex-hull flatness test (Lane
// and Riesenfeld 1980). Steps: 1. split the curve into Bezier pieces; 2. halve
// each piece until its control points lie within the tolerance of its chord;
// 3. emit the end of every accepted piece, mapped to the curve's parameter.
#include "curves/sampling.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <span>

namespace sightline::curves {

namespace {

template <glm::length_t N>
double distance_to_segment(const glm::vec<N, double>& p, const glm::vec<N, double>& a,
                           const glm::vec<N, double>& b) {
  const glm::vec<N, double> ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

constexpr int kMaxDepth = 40;

// The tolerance actually met: never below 1e-10 of the largest coordinate of
// the whole curve (about 10^6 ulp), so that a tolerance near rounding cannot
// split the curve into millions of pieces (measured on each piece instead, a
// curve through 5.6e10 and 1 was cut into pieces of 1e-3 near 1); no drawing
// resolves a finer one.
template <glm::length_t N>
double reachable(std::span<const glm::vec<N, double>> points, double tolerance) {
  double scale = 0.0;
  for (const auto& p : points) {
    for (glm::length_t c = 0; c < N; ++c) scale = std::max(scale, std::abs(p[c]));
  }
  return std::max(tolerance, 1e-10 * scale);
}

// Step 2, for the piece over [start, end] of the curve's parameter. A bound
// that is not finite (coordinates that overflow) ends the subdivision.
template <glm::length_t N>
void flatten(const BezierCurve<N>& piece, double start, double end, double tolerance, int depth,
             std::vector<CurveSample<N>>& out) {
  const double bound = chord_deviation_bound(piece);
  if (depth < kMaxDepth && std::isfinite(bound) && bound > tolerance) {
    const auto [left, right] = piece.subdivide(0.5);
    const double middle = 0.5 * (start + end);
    flatten(left, start, middle, tolerance, depth + 1, out);
    flatten(right, middle, end, tolerance, depth + 1, out);
    return;
  }
  out.push_back({end, piece.points().back()});  // Step 3
}

}  // namespace

template <glm::length_t N>
double chord_deviation_bound(const BezierCurve<N>& curve) {
  const auto points = curve.points();
  double bound = 0.0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    bound = std::max(bound, distance_to_segment<N>(points[i], points.front(), points.back()));
  }
  return bound;
}

template <glm::length_t N>
std::vector<CurveSample<N>> sample_uniform(const BSplineCurve<N>& curve, int count) {
  assert(count >= 2);
  const auto [start, end] = curve.domain();
  std::vector<double> us(count);
  for (int i = 0; i < count; ++i)
    us[i] = i + 1 == count ? end : start + (end - start) * i / (count - 1);
  std::vector<glm::vec<N, double>> points(count);
  curve.evaluate(us, points);
  std::vector<CurveSample<N>> samples(count);
  for (int i = 0; i < count; ++i) samples[i] = {us[i], points[i]};
  return samples;
}

template <glm::length_t N>
std::vector<CurveSample<N>> sample_uniform(const BezierCurve<N>& curve, int count) {
  assert(count >= 2);
  std::vector<CurveSample<N>> samples(count);
  for (int i = 0; i < count; ++i) {
    const double u = static_cast<double>(i) / (count - 1);
    samples[i] = {u, curve.evaluate(u)};
  }
  return samples;
}

template <glm::length_t N>
std::vector<CurveSample<N>> sample_adaptive(const BSplineCurve<N>& curve, double tolerance) {
  assert(tolerance > 0.0);
  const auto pieces = curve.to_bezier();  // Step 1
  double met = tolerance;
  for (const auto& piece : pieces) met = reachable<N>(piece.curve.points(), met);
  std::vector<CurveSample<N>> samples{
      {pieces.front().start, pieces.front().curve.points().front()}};
  for (const auto& piece : pieces) flatten(piece.curve, piece.start, piece.end, met, 0, samples);
  return samples;
}

template <glm::length_t N>
std::vector<CurveSample<N>> sample_adaptive(const BezierCurve<N>& curve, double tolerance) {
  assert(tolerance > 0.0);
  std::vector<CurveSample<N>> samples{{0.0, curve.points().front()}};
  flatten(curve, 0.0, 1.0, reachable<N>(curve.points(), tolerance), 0, samples);
  return samples;
}

template std::vector<CurveSample<2>> sample_uniform(const BSplineCurve<2>&, int);
template std::vector<CurveSample<3>> sample_uniform(const BSplineCurve<3>&, int);
template std::vector<CurveSample<2>> sample_uniform(const BezierCurve<2>&, int);
template std::vector<CurveSample<3>> sample_uniform(const BezierCurve<3>&, int);
template std::vector<CurveSample<2>> sample_adaptive(const BSplineCurve<2>&, double);
template std::vector<CurveSample<3>> sample_adaptive(const BSplineCurve<3>&, double);
template std::vector<CurveSample<2>> sample_adaptive(const BezierCurve<2>&, double);
template std::vector<CurveSample<3>> sample_adaptive(const BezierCurve<3>&, double);
template double chord_deviation_bound(const BezierCurve<2>&);
template double chord_deviation_bound(const BezierCurve<3>&);

}  // namespace sightline::curves
