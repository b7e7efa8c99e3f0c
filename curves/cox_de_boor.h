#pragma once

#include <span>
#include <vector>

#include "curves/knot_vector.h"

namespace sightline::curves {

// Every level of the Cox-de Boor recursion at u, for plotting:
// levels[r-1][k] = B_{k,r}(u) for r = 1..d and k = 0..n+d-r, where
//   B_{k,1}(u) = 1 if u_k <= u < u_{k+1}, else 0;
//   B_{k,r}(u) = (u - u_k)/(u_{k+r-1} - u_k) B_{k,r-1}(u)
//              + (u_{k+r} - u)/(u_{k+r} - u_{k+1}) B_{k+1,r-1}(u),  0/0 = 0.
// The spans are right-continuous except at the end of the domain u_{n+1},
// where the limit from the left is taken. Any real u is accepted (outside the
// knot range every value is 0).
std::vector<std::vector<double>> cox_de_boor(const KnotVector& knots, double u);

// The d blending functions of order d that do not vanish on span j
// (u_j <= u < u_{j+1}): out[i] = B_{j-d+1+i, d}(u), by the triangular scheme of
// de Boor (Piegl and Tiller, A2.2), in O(d^2). out.size() == d.
void nonzero_basis(const KnotVector& knots, int span, double u, std::span<double> out);

// The derivatives of those functions: result[r][i] = d^r/du^r B_{j-d+1+i,d}(u)
// for r = 0..k (Piegl and Tiller, A2.3); derivatives above the degree are 0.
std::vector<std::vector<double>> nonzero_basis_derivatives(const KnotVector& knots, int span,
                                                           double u, int k);
// The same into a flat row-major buffer: out[r * d + i], out.size() == (k+1) d.
void nonzero_basis_derivatives(const KnotVector& knots, int span, double u, int k,
                               std::span<double> out);

// All n+1 blending functions B_{0,d}(u) .. B_{n,d}(u) at a parameter u of the
// domain (clamped into it), zeros included.
std::vector<double> blending_values(const KnotVector& knots, double u);

}  // namespace sightline::curves
