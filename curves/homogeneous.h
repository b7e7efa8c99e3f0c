#pragma once

#include <cassert>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bernstein.h"

namespace sightline::curves {

// Rational curves are evaluated in homogeneous space: a control point p with
// weight w becomes (w p, w), every algorithm runs there unchanged, and the
// result is projected back by dividing by the last coordinate.

template <glm::length_t N>
glm::vec<N + 1, double> to_homogeneous(const glm::vec<N, double>& p, double w) {
  glm::vec<N + 1, double> h(0.0);
  for (glm::length_t i = 0; i < N; ++i) h[i] = p[i] * w;
  h[N] = w;
  return h;
}

template <glm::length_t N>
glm::vec<N - 1, double> from_homogeneous(const glm::vec<N, double>& h) {
  glm::vec<N - 1, double> p(0.0);
  for (glm::length_t i = 0; i + 1 < N; ++i) p[i] = h[i] / h[N - 1];
  return p;
}

// The derivatives C, C', ..., C^(k) of the rational curve C = A / w from the
// derivatives of its homogeneous form H = (A, w), by the quotient rule
// C^(k) = (A^(k) - sum_{i=1}^{k} C(k,i) w^(i) C^(k-i)) / w (Piegl and Tiller,
// The NURBS Book, eq. 4.8).
template <glm::length_t N>
void rational_derivatives(std::span<const glm::vec<N + 1, double>> homogeneous,
                          std::span<glm::vec<N, double>> result) {
  assert(!homogeneous.empty() && result.size() == homogeneous.size());
  const double w = homogeneous[0][N];
  for (std::size_t k = 0; k < homogeneous.size(); ++k) {
    glm::vec<N, double> value(0.0);
    for (glm::length_t c = 0; c < N; ++c) value[c] = homogeneous[k][c];
    for (std::size_t i = 1; i <= k; ++i) {
      value -=
          binomial(static_cast<int>(k), static_cast<int>(i)) * homogeneous[i][N] * result[k - i];
    }
    result[k] = value / w;
  }
}

template <glm::length_t N>
std::vector<glm::vec<N, double>> rational_derivatives(
    std::span<const glm::vec<N + 1, double>> homogeneous) {
  std::vector<glm::vec<N, double>> result(homogeneous.size());
  rational_derivatives<N>(homogeneous, result);
  return result;
}

}  // namespace sightline::curves
