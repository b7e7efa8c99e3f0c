// Global cubic B-spline interpolation (Piegl and Tiller, The NURBS Book,
// sec. 9.2.1, eqs. 9.3-9.8). Steps: 1. parameters t_k; 2. knots by averaging;
// 3. the collocation matrix B_{i,d}(t_k), banded with d non-zeros a row;
// 4. banded Gaussian elimination without pivoting, which is stable for this
// totally positive matrix (de Boor 1976).
#include "curves/cubic_interpolation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/input_error.h"
#include "curves/control_points.h"
#include "curves/cox_de_boor.h"

namespace sightline::curves {

template <glm::length_t N>
BSplineCurve<N> interpolate_cubic(std::span<const glm::vec<N, double>> q,
                                  Parametrization parametrization,
                                  std::vector<double>* parameters) {
  check_control_points<N>(q, {}, 2);
  const int m = static_cast<int>(q.size()) - 1;
  const int p = std::min(3, m);
  const int d = p + 1;
  // Step 1.
  std::vector<double> t(m + 1, 0.0);
  for (int k = 1; k <= m; ++k) {
    const double chord = glm::length(q[k] - q[k - 1]);
    if (!(chord > 0.0)) {
      throw core::InputError("points[" + std::to_string(k) + "] equals points[" +
                             std::to_string(k - 1) +
                             "]; interpolation needs distinct consecutive points");
    }
    const double step = parametrization == Parametrization::uniform       ? 1.0
                        : parametrization == Parametrization::centripetal ? std::sqrt(chord)
                                                                          : chord;
    t[k] = t[k - 1] + step;
  }
  for (double& value : t) value /= t[m];
  t[m] = 1.0;
  // Step 2.
  std::vector<double> knots(m + d + 1, 0.0);
  for (int j = m + 1; j <= m + d; ++j) knots[j] = 1.0;
  for (int j = 1; j <= m - p; ++j) {
    double sum = 0.0;
    for (int i = j; i < j + p; ++i) sum += t[i];
    knots[j + p] = sum / p;
  }
  const KnotVector kv = KnotVector::nonuniform(knots, m + 1, d);
  // Step 3: row k holds B_{i,d}(t_k) for columns i in [first[k], first[k] + p].
  std::vector<std::vector<double>> band(m + 1, std::vector<double>(d, 0.0));
  std::vector<int> first(m + 1);
  for (int k = 0; k <= m; ++k) {
    const int span = kv.find_span(t[k]);
    first[k] = span - p;
    nonzero_basis(kv, span, t[k], band[k]);
  }
  std::vector<glm::vec<N, double>> rhs(q.begin(), q.end());
  // Step 4: dense rows within the band; entry (k, c) is band[k][c - first[k]].
  // Forward elimination: each row below k that has a non-zero in column k.
  auto at = [&](int row, int col) -> double& { return band[row][col - first[row]]; };
  for (int k = 0; k <= m; ++k) {
    const double pivot = at(k, k);
    for (int r = k + 1; r <= m && first[r] <= k; ++r) {
      const double factor = at(r, k) / pivot;
      if (factor == 0.0) continue;
      for (int c = k; c <= std::min(first[k] + p, m); ++c) {
        if (c - first[r] >= 0 && c - first[r] <= p) at(r, c) -= factor * at(k, c);
      }
      rhs[r] -= factor * rhs[k];
    }
  }
  std::vector<glm::vec<N, double>> control(m + 1);
  for (int k = m; k >= 0; --k) {
    glm::vec<N, double> value = rhs[k];
    for (int c = k + 1; c <= std::min(first[k] + p, m); ++c) value -= at(k, c) * control[c];
    control[k] = value / at(k, k);
  }
  if (parameters) *parameters = t;
  return BSplineCurve<N>(std::move(control), kv);
}

template BSplineCurve<2> interpolate_cubic<2>(std::span<const glm::dvec2>, Parametrization,
                                              std::vector<double>*);
template BSplineCurve<3> interpolate_cubic<3>(std::span<const glm::dvec3>, Parametrization,
                                              std::vector<double>*);

}  // namespace sightline::curves
