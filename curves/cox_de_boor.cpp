// B-spline blending functions: the Cox-de Boor recursion (Cox 1972, de Boor
// 1972) level by level, and the triangular scheme for the non-zero functions
// and their derivatives (Piegl and Tiller, The NURBS Book, A2.2 and A2.3).
#include "curves/cox_de_boor.h"

#include <algorithm>
#include <cassert>

namespace sightline::curves {

namespace {

// a / b with 0/0 (and any division by a zero-length knot span) taken as 0.
double ratio(double a, double b) {
  return b == 0.0 ? 0.0 : a / b;
}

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

void nonzero_basis_derivatives(const KnotVector& knots, int span, double u, int k,
                               std::span<double> out) {
  const int p = knots.degree();
  const int w = p + 1;
  assert(static_cast<int>(out.size()) == (k + 1) * w);
  // Scratch: ndu (w x w), left, right (w each), a (2 x w); on the stack for
  // the usual degrees.
  constexpr int kStack = 16 * 16 + 4 * 16;
  double stack[kStack];
  std::vector<double> heap;
  double* scratch = stack;
  if (w * w + 4 * w > kStack) {
    heap.resize(w * w + 4 * w);
    scratch = heap.data();
  }
  double* ndu = scratch;  // ndu[i * w + j]
  double* left = ndu + w * w;
  double* right = left + w;
  double* a = right + w;  // rows a[0..w), a[w..2w)
  auto N = [&](int i, int j) -> double& { return ndu[i * w + j]; };
  N(0, 0) = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      N(j, r) = right[r + 1] + left[j - r];  // lower triangle: knot differences
      const double temp = N(r, j - 1) / N(j, r);
      N(r, j) = saved + right[r + 1] * temp;  // upper triangle: basis functions
      saved = left[j - r] * temp;
    }
    N(j, j) = saved;
  }
  std::fill(out.begin(), out.end(), 0.0);
  for (int j = 0; j <= p; ++j) out[j] = N(j, p);
  const int top = std::min(k, p);
  for (int r = 0; r <= p; ++r) {
    double* s1 = a;
    double* s2 = a + w;
    s1[0] = 1.0;
    for (int order = 1; order <= top; ++order) {
      double d = 0.0;
      const int rk = r - order;
      const int pk = p - order;
      if (r >= order) {
        s2[0] = s1[0] / N(pk + 1, rk);
        d = s2[0] * N(rk, pk);
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? order - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        s2[j] = (s1[j] - s1[j - 1]) / N(pk + 1, rk + j);
        d += s2[j] * N(rk + j, pk);
      }
      if (r <= pk) {
        s2[order] = -s1[order - 1] / N(pk + 1, r);
        d += s2[order] * N(r, pk);
      }
      out[order * w + r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int order = 1; order <= top; ++order) {
    for (int j = 0; j <= p; ++j) out[order * w + j] *= factor;
    factor *= p - order;
  }
}

std::vector<std::vector<double>> nonzero_basis_derivatives(const KnotVector& knots, int span,
                                                           double u, int k) {
  const int w = knots.order();
  std::vector<double> flat((k + 1) * w);
  nonzero_basis_derivatives(knots, span, u, k, flat);
  std::vector<std::vector<double>> ders(k + 1);
  for (int r = 0; r <= k; ++r) ders[r].assign(flat.begin() + r * w, flat.begin() + (r + 1) * w);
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
