#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "curves/bezier_curve.h"

namespace sightline::curves {

// A point of a surface with its first partial derivatives.
struct SurfacePoint {
  glm::dvec3 point;
  glm::dvec3 du;  // dS/du
  glm::dvec3 dv;  // dS/dv
};

// A tensor-product Bezier patch of degree m in u and n in v, polynomial or
// rational: S(u, v) = sum_ij w_ij p_ij BEZ_{i,m}(u) BEZ_{j,n}(v) / sum_ij w_ij
// BEZ_{i,m}(u) BEZ_{j,n}(v) on [0, 1]^2. Control points are row-major:
// points[i * (n+1) + j] is p_ij, i along u.
class BezierPatch {
 public:
  // Throws core::InputError when the point count is not (m+1)(n+1), a degree is
  // below 1, or on non-finite points and weights that are not positive.
  BezierPatch(int degree_u, int degree_v, std::vector<glm::dvec3> points,
              std::vector<double> weights = {});

  int degree_u() const { return degree_u_; }
  int degree_v() const { return degree_v_; }
  std::span<const glm::dvec3> points() const { return points_; }
  std::span<const double> weights() const { return weights_; }
  bool is_rational() const { return !weights_.empty(); }
  const glm::dvec3& point(int i, int j) const { return points_[i * (degree_v_ + 1) + j]; }

  // S(u, v), by de Casteljau in u (column by column) and then in v.
  glm::dvec3 evaluate(double u, double v) const;
  // S, S_u and S_v, from the two iso-parameter curves through (u, v).
  SurfacePoint derivatives(double u, double v) const;
  // The unit normal S_u x S_v / |S_u x S_v|. Where the cross product vanishes
  // (a patch edge collapsed to a point, as at the teapot's lid and bottom
  // poles) the limit from inside the patch is taken.
  glm::dvec3 normal(double u, double v) const;

  // The iso-parameter curve S(u, .) (a curve in v) and S(., v) (a curve in u).
  BezierCurve3 iso_u(double u) const;
  BezierCurve3 iso_v(double v) const;

 private:
  int degree_u_, degree_v_;
  std::vector<glm::dvec3> points_;
  std::vector<double> weights_;
};

// The unit normal S_u x S_v / |S_u x S_v| from the partial derivatives of a
// surface, or the zero vector where the cross product vanishes (below 1e-12 of
// |S_u| |S_v|): a degenerate point.
glm::dvec3 unit_normal(const SurfacePoint& s);

}  // namespace sightline::curves
