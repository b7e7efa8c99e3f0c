#pragma once

#include <span>
#include <vector>

namespace sightline::curves {

// The binomial coefficient C(n, k) as a double (exact while it is below 2^53,
// which holds for every n <= 56); 0 when k < 0 or k > n.
double binomial(int n, int k);

// The Bezier blending function BEZ_{k,n}(u) = C(n,k) u^k (1-u)^(n-k), for
// 0 <= k <= n; 0 for any other k. Defined for every real u.
double bernstein(int k, int n, double u);

// All n+1 blending functions BEZ_{0,n}(u) .. BEZ_{n,n}(u) into `out`
// (out.size() == n+1), by the triangular recursion
// BEZ_{k,n} = (1-u) BEZ_{k,n-1} + u BEZ_{k-1,n-1}, which is stable at any degree.
void bernstein_all(double u, std::span<double> out);

// The coefficients of the product of two polynomials given in Bernstein form of
// degrees a.size()-1 and b.size()-1, in the Bernstein basis of the sum of the
// degrees: c_k = sum_{i+j=k} C(m,i) C(n,j) / C(m+n,k) a_i b_j.
std::vector<double> bernstein_multiply(std::span<const double> a, std::span<const double> b);

}  // namespace sightline::curves
