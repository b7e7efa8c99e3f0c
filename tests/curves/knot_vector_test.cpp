#include "curves/knot_vector.h"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace sightline::curves {
namespace {

std::vector<double> values(const KnotVector& k) {
  return {k.knots().begin(), k.knots().end()};
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(KnotVector, OpenKnotsForFourPointsOfOrderThree) {
  // The classic example: n = 3, d = 3 gives {0, 0, 0, 1, 2, 2, 2}.
  const auto k = KnotVector::open(4, 3);
  EXPECT_EQ(values(k), (std::vector<double>{0, 0, 0, 1, 2, 2, 2}));
  EXPECT_EQ(k.domain(), std::make_pair(0.0, 2.0));
  EXPECT_EQ(k.kind(), KnotKind::open);
}

TEST(KnotVector, OpenKnotsFollowTheDefinition) {
  for (int count = 2; count <= 12; ++count) {
    for (int d = 2; d <= count; ++d) {
      const auto k = KnotVector::open(count, d);
      const int n = count - 1;
      ASSERT_EQ(k.size(), n + d + 1);
      for (int j = 0; j <= n + d; ++j) {
        const double expected = j < d ? 0 : (j <= n ? j - d + 1 : n - d + 2);
        EXPECT_EQ(k[j], expected) << "n=" << n << " d=" << d << " j=" << j;
      }
    }
  }
}

TEST(KnotVector, PeriodicKnotsAreIntegersWithTheInnerDomain) {
  const auto k = KnotVector::periodic(4, 3);
  EXPECT_EQ(values(k), (std::vector<double>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(k.domain(), std::make_pair(2.0, 4.0));
}

TEST(KnotVector, FindSpanIsRightContinuousWithTheLeftLimitAtTheEnd) {
  const auto k = KnotVector::open(5, 3);  // {0,0,0,1,2,3,3,3}
  EXPECT_EQ(k.find_span(0.0), 2);
  EXPECT_EQ(k.find_span(0.5), 2);
  EXPECT_EQ(k.find_span(1.0), 3);
  EXPECT_EQ(k.find_span(2.999), 4);
  EXPECT_EQ(k.find_span(3.0), 4);
  EXPECT_EQ(k.find_span(-1.0), 2);
  EXPECT_EQ(k.find_span(7.0), 4);
}

TEST(KnotVector, FindSpanSkipsEmptySpansAtRepeatedKnots) {
  const auto k = KnotVector::nonuniform({0, 0, 0, 1, 1, 2, 2, 2}, 5, 3);
  EXPECT_EQ(k.find_span(1.0), 4);
  EXPECT_EQ(k.find_span(0.999), 2);
  EXPECT_EQ(k.multiplicity(1.0), 2);
}

TEST(KnotVector, ValidationNamesTheRuleBroken) {
  EXPECT_EQ(message_of([] {
              KnotVector::nonuniform({0, 0, 0, 1, 0.5, 2, 2, 2}, 5, 3);
            }),
            "knots[4] = 0.5 is less than knots[3] = 1; knots must be non-decreasing");
  EXPECT_EQ(message_of([] {
              KnotVector::nonuniform({0, 0, 0, 1, 2, 2}, 5, 3);
            }),
            "knots: 6 knots given; 5 control points of order 3 (degree 2) need n+d+1 = 8");
  EXPECT_EQ(message_of([] { KnotVector::open(4, 5); }),
            "order: order d = 5 (degree 4) needs at least 5 control points, but 4 are given; the "
            "order must satisfy 2 <= d <= n+1");
  EXPECT_EQ(message_of([] { KnotVector::periodic(4, 1); }),
            "order: order d = 1 (degree 0) is below 2; the order must satisfy 2 <= d <= n+1");
  EXPECT_EQ(message_of([] {
              KnotVector::nonuniform({0, 0, 0, 1, 1, 1, 1, 2, 2, 2}, 7, 3);
            }),
            "knots[6] = 1 is repeated 4 times; a knot's multiplicity must not exceed the order "
            "d = 3");
  EXPECT_EQ(message_of([] {
              KnotVector::nonuniform({0, 1, 1, 1, 2}, 2, 3);
            }),
            "order: order d = 3 (degree 2) needs at least 3 control points, but 2 are given; the "
            "order must satisfy 2 <= d <= n+1");
  EXPECT_EQ(message_of([] {
              KnotVector::nonuniform({0, 1, 1, 2}, 2, 2);
            }),
            "knots: the domain [u_1, u_2] = [1, 1] is empty; it must have positive length");
  EXPECT_EQ(message_of([] {
              KnotVector::nonuniform({0, 0, NAN, 1}, 2, 2);
            }),
            "knots[2] = nan is not finite");
}

TEST(KnotVector, FindSpanAgreesWithALinearScanOnCrowdedKnots) {
  // Knots crowded at one end defeat the lookup table's cells; the search must
  // still find the span u_j <= u < u_{j+1}.
  std::vector<double> knots{0, 0, 0};
  for (int i = 1; i <= 40; ++i) knots.push_back(1.0 - std::pow(0.5, i));
  knots.insert(knots.end(), 3, 1.0);
  const int count = static_cast<int>(knots.size()) - 3;
  const auto k = KnotVector::nonuniform(knots, count, 3);
  for (int s = 0; s <= 10000; ++s) {
    const double u = s / 10000.0;
    int expected = 2;
    for (int j = 2; j < count; ++j) {
      if (knots[j] <= u && knots[j] < knots[j + 1]) expected = j;
    }
    EXPECT_EQ(k.find_span(u), expected) << "u=" << u;
  }
}

TEST(KnotVector, MultiplicityEqualToTheOrderIsAllowedInside) {
  EXPECT_NO_THROW(KnotVector::nonuniform({0, 0, 0, 1, 1, 1, 2, 2, 2}, 6, 3));
}

}  // namespace
}  // namespace sightline::curves
