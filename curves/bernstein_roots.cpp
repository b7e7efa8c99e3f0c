// Roots of a polynomial in Bernstein form (Lane and Riesenfeld 1981; Schneider,
// "Solving the nearest-point-on-curve problem", Graphics Gems 1990; Sederberg
// and Nishita's Bezier clipping, 1990). Steps: 1. prune a piece whose
// coefficients all have one sign (its graph lies in the convex hull of the
// control points (k/m, c_k)); 2. clip the piece to the interval where that hull
// crosses zero; 3. with exactly one sign change (Descartes' rule for the
// Bernstein basis) find the single root by safeguarded Newton; 4. otherwise
// halve the piece and recurse.
#include "curves/bernstein_roots.h"

#include <algorithm>
#include <cmath>

#include "curves/bezier_curve.h"

namespace sightline::curves {

namespace {

constexpr int kMaxDepth = 80;
constexpr double kWidth = 1e-15;

int sign_changes(std::span<const double> c) {
  int changes = 0;
  int last = 0;
  for (double value : c) {
    const int s = value > 0.0 ? 1 : (value < 0.0 ? -1 : 0);
    if (s == 0) continue;
    if (last != 0 && s != last) ++changes;
    last = s;
  }
  return changes;
}

// The coefficients of the same polynomial over [a, b] of the current piece's
// [0, 1], by two de Casteljau splits.
std::vector<double> restrict_to(std::vector<double> c, double a, double b) {
  const std::size_t m = c.size() - 1;
  auto split_right = [&](double t) {  // keep [t, 1]
    for (std::size_t level = 1; level <= m; ++level) {
      for (std::size_t i = 0; i + level <= m; ++i) c[i] = (1.0 - t) * c[i] + t * c[i + 1];
    }
  };
  auto split_left = [&](double t) {  // keep [0, t]
    for (std::size_t level = 1; level <= m; ++level) {
      for (std::size_t i = m; i >= level; --i) c[i] = (1.0 - t) * c[i - 1] + t * c[i];
    }
  };
  if (a > 0.0) split_right(a);
  if (b < 1.0) split_left((b - a) / (1.0 - a));
  return c;
}

// Step 2: the interval of [0, 1] where the convex hull of the points (k/m, c_k)
// meets the axis: the extreme crossings of all segments between points on
// opposite sides (or on the axis).
bool hull_crossing(std::span<const double> c, double& lo, double& hi) {
  const double m = static_cast<double>(c.size() - 1);
  lo = 1.0;
  hi = 0.0;
  bool found = false;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] == 0.0) {
      lo = std::min(lo, i / m);
      hi = std::max(hi, i / m);
      found = true;
      continue;
    }
    for (std::size_t j = i + 1; j < c.size(); ++j) {
      if ((c[i] < 0.0) == (c[j] < 0.0) && c[j] != 0.0) continue;
      const double t = (i + (j - i) * c[i] / (c[i] - c[j])) / m;
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      found = true;
    }
  }
  lo = std::clamp(lo, 0.0, 1.0);
  hi = std::clamp(hi, 0.0, 1.0);
  return found;
}

// Step 3: the single root in [0, 1] of a polynomial with c_0 and c_m of
// opposite signs, by Newton steps kept inside a shrinking bracket.
double single_root(std::span<const double> c) {
  const int m = static_cast<int>(c.size()) - 1;
  std::vector<double> derivative(m);
  for (int k = 0; k < m; ++k) derivative[k] = m * (c[k + 1] - c[k]);
  double lo = 0.0, hi = 1.0;
  const bool rising = c.back() > c.front();
  double t = c.front() / (c.front() - c.back());  // the chord's crossing
  for (int iteration = 0; iteration < 100 && hi - lo > 1e-17; ++iteration) {
    const double f = de_casteljau<double>(c, t);
    if (f == 0.0) return t;
    if ((f < 0.0) == rising)
      lo = t;
    else
      hi = t;
    const double df = de_casteljau<double>(derivative, t);
    double next = df != 0.0 ? t - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 1e-16) return next;
    t = next;
  }
  return t;
}

// Steps 1-4 on the piece [a, b] of the original parameter.
void isolate(const std::vector<double>& c, double a, double b, int depth,
             std::vector<double>& roots) {
  if (sign_changes(c) == 0) {  // Step 1 (zeros at the ends are roots)
    if (c.front() == 0.0) roots.push_back(a);
    if (c.back() == 0.0) roots.push_back(b);
    return;
  }
  if (b - a <= kWidth || depth >= kMaxDepth) {
    roots.push_back(0.5 * (a + b));
    return;
  }
  if (sign_changes(c) == 1 && c.front() != 0.0 && c.back() != 0.0) {  // Step 3
    roots.push_back(a + (b - a) * single_root(c));
    return;
  }
  double lo, hi;
  if (!hull_crossing(c, lo, hi)) return;
  if (hi - lo < 0.5) {  // Step 2: clip, keeping a margin for rounding
    const double margin = 1e-12;
    lo = std::max(0.0, lo - margin);
    hi = std::min(1.0, hi + margin);
    if (lo > 0.0 || hi < 1.0) {
      isolate(restrict_to(c, lo, hi), a + (b - a) * lo, a + (b - a) * hi, depth + 1, roots);
      return;
    }
  }
  // Step 4.
  const std::vector<double> left = restrict_to(c, 0.0, 0.5);
  const std::vector<double> right = restrict_to(c, 0.5, 1.0);
  const double middle = 0.5 * (a + b);
  isolate(left, a, middle, depth + 1, roots);
  isolate(right, middle, b, depth + 1, roots);
}

}  // namespace

std::vector<double> bernstein_roots(std::span<const double> coefficients) {
  std::vector<double> roots;
  if (coefficients.empty()) return roots;
  if (std::all_of(coefficients.begin(), coefficients.end(), [](double v) { return v == 0.0; })) {
    return roots;
  }
  isolate(std::vector<double>(coefficients.begin(), coefficients.end()), 0.0, 1.0, 0, roots);
  std::sort(roots.begin(), roots.end());
  std::vector<double> unique;
  for (double r : roots) {
    if (unique.empty() || r - unique.back() > 1e-12) unique.push_back(r);
  }
  return unique;
}

}  // namespace sightline::curves
