#pragma once

#include <span>
#include <vector>

namespace sightline::curves {

// Every root in [0, 1] of the polynomial sum_k c_k BEZ_{k,m}(t), m = c.size()-1,
// in increasing order, each to about 1e-15. Roots are isolated by de Casteljau
// subdivision with convex-hull pruning: a piece whose coefficients' convex hull
// does not cross zero has no root, the piece is clipped to the interval where
// it does, and a piece with one sign change has exactly one root, which a
// safeguarded Newton iteration finds. A multiple root is reported once. The
// zero polynomial has no isolated roots and returns none.
std::vector<double> bernstein_roots(std::span<const double> coefficients);

}  // namespace sightline::curves
