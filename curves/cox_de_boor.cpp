// B-spline blending functions: the Cox-de Boor recursion (Cox 1972, de Boor
// 1972) level by level, and the triangular scheme for the non-zero functions
// and their derivatives (Piegl and Tiller, The NURBS Book, A2.2 and A2.3).
#include "curves/cox_de_boor.h"

#include <algorithm>
#include <cassert>

namespace sightline::curves {

namespace {

// a / b with 0/0 (and any division by a zero-length knot span) taken as 0.
double ratio(double a, double b) { return b == 0.0 ? 0.0 : a / b; }

}  // namespace

std::vector<std::vector<double>> cox_de_boor(const KnotVector& knots, double u) {
  const int d = knots.order();
  const int m = knots.size();  // n+d+1 knots
  const auto [start, end] = knots.domain();
  (void)start;
  std::vector<std::vector<double>> levels(d);
  // Level 1: the indicator of each span; at the domain end only the last
  // non-empty span of the domain holds u (the limit from the left).
  levels[0].assign(m - 1, 0.0);
  if (u == end) {
    levels[0][knots.find_span(u)] = 1.0;
  } else {
    for (int k = 0; k + 1 < m; ++k) {
      if (knots[k] <= u && u < knots[k + 1]) levels[0][k] = 1.0;
    }
  }
  for (int r = 2; r <= d; ++r) {
    const auto& below = levels[r - 2];
    auto& level = levels[r - 1];
    level.assign(m - r, 0.0);
    for (int k = 0; k < m - r; ++k) {
      level[k] = ratio(u - knots[k], knots[k + r - 1] - knots[k]) * below[k] +
                 ratio(knots[k + r] - u, knots[k + r] - knots[k + 1]) * below[k + 1];
    }
  }
  return levels;
}

void nonzero_basis(const KnotVector& knots, int span, double u, std::span<double> out) {
  const int p = knots.degree();
  assert(static_cast<int>(out.size()) == p + 1);
  constexpr int kStack = 32;
  double left_stack[kStack], right_stack[kStack];
  std::vector<double> heap;
  double* left = left_stack;
  double* right = right_stack;
  if (p + 1 > kStack) {
    heap.resize(2 * (p + 1));
    left = heap.data();
    right = heap.data() + p + 1;
  }
  out[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
}

std::vector<std::vector<double>> nonzero_basis_derivatives(const KnotVector& knots, int span,
                                                           double u, int k) {
  const int p = knots.degree();
  std::vector<std::vector<double>> ndu(p + 1, std::vector<double>(p + 1, 0.0));
  std::vector<double> left(p + 1), right(p + 1);
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;  // upper triangle: basis functions
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  std::vector<std::vector<double>> ders(k + 1, std::vector<double>(p + 1, 0.0));
  for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
  std::vector<std::vector<double>> a(2, std::vector<double>(p + 1, 0.0));
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int order = 1; order <= std::min(k, p); ++order) {
      double d = 0.0;
      const int rk = r - order;
      const int pk = p - order;
      if (r >= order) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? order - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][order] = -a[s1][order - 1] / ndu[pk + 1][r];
        d += a[s2][order] * ndu[r][pk];
      }
      ders[order][r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int order = 1; order <= std::min(k, p); ++order) {
    for (int j = 0; j <= p; ++j) ders[order][j] *= factor;
    factor *= p - order;
  }
  return ders;
}

std::vector<double> blending_values(const KnotVector& knots, double u) {
  const auto [start, end] = knots.domain();
  u = std::clamp(u, start, end);
  const int span = knots.find_span(u);
  std::vector<double> local(knots.order());
  nonzero_basis(knots, span, u, local);
  std::vector<double> all(knots.control_count(), 0.0);
  for (int i = 0; i < knots.order(); ++i) all[span - knots.degree() + i] = local[i];
  return all;
}

}  // namespace sightline::curves
