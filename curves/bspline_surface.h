#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bezier_patch.h"
#include "curves/bspline_curve.h"
#include "curves/knot_vector.h"

namespace sightline::curves {

// A tensor-product B-spline surface, each direction with its own order and
// knot vector (periodic, open or non-uniform), polynomial or rational (NURBS):
// S(u, v) = sum_ij w_ij p_ij B_i(u) B_j(v) / sum_ij w_ij B_i(u) B_j(v) over the
// product of the two domains. Control points are row-major:
// points[i * count_v + j], i along u.
class BSplineSurface {
 public:
  // Throws core::InputError when the point count is not count_u * count_v of the two
  // knot vectors, or on non-finite points and weights that are not positive.
  BSplineSurface(KnotVector knots_u, KnotVector knots_v, std::vector<glm::dvec3> points,
                 std::vector<double> weights = {});

  const KnotVector& knots_u() const { return knots_u_; }
  const KnotVector& knots_v() const { return knots_v_; }
  int count_u() const { return knots_u_.control_count(); }
  int count_v() const { return knots_v_.control_count(); }
  std::span<const glm::dvec3> points() const { return points_; }
  std::span<const double> weights() const { return weights_; }
  bool is_rational() const { return !weights_.empty(); }
  std::pair<double, double> domain_u() const { return knots_u_.domain(); }
  std::pair<double, double> domain_v() const { return knots_v_.domain(); }

  // S(u, v) from the non-zero blending functions of both directions, O(d_u d_v).
  glm::dvec3 evaluate(double u, double v) const;
  // S, S_u and S_v (the quotient rule when rational).
  SurfacePoint derivatives(double u, double v) const;
  // The unit normal S_u x S_v / |S_u x S_v|, with the limit from inside the
  // domain where the cross product vanishes (poles of revolved surfaces).
  glm::dvec3 normal(double u, double v) const;

  // The iso-parameter curves S(u, .) (in v) and S(., v) (in u).
  BSplineCurve3 iso_u(double u) const;
  BSplineCurve3 iso_v(double v) const;

 private:
  KnotVector knots_u_, knots_v_;
  std::vector<glm::dvec3> points_;
  std::vector<double> weights_;
};

}  // namespace sightline::curves
