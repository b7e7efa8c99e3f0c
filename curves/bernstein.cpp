#include "curves/bernstein.h"

#include <cassert>
#include <cmath>

namespace sightline::curves {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  if (k > n - k) k = n - k;
  double result = 1.0;
  for (int i = 1; i <= k; ++i) {
    // result * (n - k + i) is divisible by i at every step, so each partial
    // product is itself a binomial coefficient and exact while below 2^53.
    result = result * (n - k + i) / i;
  }
  return std::round(result);
}

double bernstein(int k, int n, double u) {
  if (k < 0 || k > n) return 0.0;
  return binomial(n, k) * std::pow(u, k) * std::pow(1.0 - u, n - k);
}

void bernstein_all(double u, std::span<double> out) {
  assert(!out.empty());
  const int n = static_cast<int>(out.size()) - 1;
  const double v = 1.0 - u;
  out[0] = 1.0;
  for (int level = 1; level <= n; ++level) {
    double carry = 0.0;
    for (int k = 0; k < level; ++k) {
      const double value = out[k];
      out[k] = carry + v * value;
      carry = u * value;
    }
    out[level] = carry;
  }
}

std::vector<double> bernstein_multiply(std::span<const double> a, std::span<const double> b) {
  assert(!a.empty() && !b.empty());
  const int m = static_cast<int>(a.size()) - 1;
  const int n = static_cast<int>(b.size()) - 1;
  std::vector<double> c(m + n + 1, 0.0);
  for (int i = 0; i <= m; ++i) {
    const double ai = binomial(m, i) * a[i];
    for (int j = 0; j <= n; ++j) c[i + j] += ai * binomial(n, j) * b[j];
  }
  for (int k = 0; k <= m + n; ++k) c[k] /= binomial(m + n, k);
  return c;
}

}  // namespace sightline::curves
