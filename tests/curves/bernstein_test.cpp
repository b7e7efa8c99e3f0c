#include "curves/bernstein.h"

#include <random>

#include <gtest/gtest.h>

namespace sightline::curves {
namespace {

TEST(Bernstein, BinomialCoefficientsAreExact) {
  EXPECT_EQ(binomial(0, 0), 1.0);
  EXPECT_EQ(binomial(5, 2), 10.0);
  EXPECT_EQ(binomial(20, 10), 184756.0);
  EXPECT_EQ(binomial(56, 28), 7648690600760440.0);
  EXPECT_EQ(binomial(4, -1), 0.0);
  EXPECT_EQ(binomial(4, 5), 0.0);
}

TEST(Bernstein, CubicBlendingFunctionsAtThirds) {
  // BEZ_{k,3}(u) at u = 0, 1/3, 2/3, 1: (1,0,0,0), (8,12,6,1)/27,
  // (1,6,12,8)/27, (0,0,0,1).
  const double table[4][4] = {{1, 0, 0, 0},
                              {8.0 / 27, 12.0 / 27, 6.0 / 27, 1.0 / 27},
                              {1.0 / 27, 6.0 / 27, 12.0 / 27, 8.0 / 27},
                              {0, 0, 0, 1}};
  const double us[4] = {0.0, 1.0 / 3, 2.0 / 3, 1.0};
  for (int i = 0; i < 4; ++i) {
    double all[4];
    bernstein_all(us[i], all);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(bernstein(k, 3, us[i]), table[i][k], 1e-15) << "u=" << us[i] << " k=" << k;
      EXPECT_NEAR(all[k], table[i][k], 1e-15) << "u=" << us[i] << " k=" << k;
    }
  }
}

TEST(Bernstein, PartitionOfUnityAndNonNegativity) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int n = 0; n <= 25; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const double u = uniform(rng);
      std::vector<double> all(n + 1);
      bernstein_all(u, all);
      double sum = 0.0;
      for (double v : all) {
        EXPECT_GE(v, 0.0);
        sum += v;
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "n=" << n << " u=" << u;
    }
  }
}

TEST(Bernstein, ProductOfPolynomialsMatchesPointwiseProduct) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coefficient(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE(trial);
    std::vector<double> a(1 + trial % 5), b(1 + trial % 7);
    for (auto& v : a) v = coefficient(rng);
    for (auto& v : b) v = coefficient(rng);
    const auto c = bernstein_multiply(a, b);
    ASSERT_EQ(c.size(), a.size() + b.size() - 1);
    for (double u : {0.0, 0.2, 0.5, 0.9, 1.0}) {
      auto value = [u](const std::vector<double>& coefficients) {
        std::vector<double> basis(coefficients.size());
        bernstein_all(u, basis);
        double sum = 0.0;
        for (std::size_t k = 0; k < basis.size(); ++k) sum += basis[k] * coefficients[k];
        return sum;
      };
      EXPECT_NEAR(value(c), value(a) * value(b), 1e-12);
    }
  }
}

}  // namespace
}  // namespace sightline::curves
