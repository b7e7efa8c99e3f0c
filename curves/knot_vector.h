#pragma once

#include <span>
#include <utility>
#include <vector>

namespace sightline::curves {

enum class KnotKind { periodic, open, nonuniform };

// A B-spline knot vector u_0 .. u_{n+d} for n+1 control points and order d
// (degree d-1), in the notation of DESIGN.md:
//   periodic: u_j = j, domain [u_{d-1}, u_{n+1}];
//   open:     u_j = 0 for j < d, j-d+1 for d <= j <= n, n-d+2 for j > n;
//   nonuniform: given, validated.
// Every knot vector satisfies: 2 <= d <= n+1, n+d+1 finite non-decreasing knots,
// no knot repeated more than d times, and a non-empty domain.
class KnotVector {
 public:
  // Throw core::InputError when the order is out of range ("order d = 5 needs at
  // least 5 control points, but 4 are given; the order must satisfy
  // 2 <= d <= n+1").
  static KnotVector periodic(int control_count, int order);
  static KnotVector open(int control_count, int order);
  // Throws core::InputError naming the knot and the rule broken ("knots[4] = 0.5 is
  // less than knots[3] = 1; knots must be non-decreasing").
  static KnotVector nonuniform(std::vector<double> knots, int control_count, int order);

  KnotKind kind() const { return kind_; }
  int order() const { return order_; }
  int degree() const { return order_ - 1; }
  int control_count() const { return static_cast<int>(knots_.size()) - order_; }
  std::span<const double> knots() const { return knots_; }
  double operator[](int j) const { return knots_[j]; }
  int size() const { return static_cast<int>(knots_.size()); }

  // The parametric domain [u_{d-1}, u_{n+1}] on which the curve is evaluated.
  std::pair<double, double> domain() const { return {knots_[order_ - 1], knots_[control_count()]}; }

  // The span index j, d-1 <= j <= n, with u_j <= u < u_{j+1} (right-continuous);
  // at and beyond the end of the domain the last non-empty span (the limit
  // from the left), before its start the first one. O(1) for knots spread
  // evenly over the domain (a table of one cell per span), O(log n) at worst.
  int find_span(double u) const;

  // How many knots equal u exactly.
  int multiplicity(double u) const;

 private:
  KnotVector(std::vector<double> knots, int order, KnotKind kind);
  int search(double u) const;  // binary search within the domain's spans
  std::vector<double> knots_;
  int order_;
  KnotKind kind_;
  int first_span_;  // the first non-empty span >= d-1
  int last_span_;   // the last non-empty span <= n
  // cell c of the domain, [a + c w, a + (c+1) w), starts in span cells_[c].
  std::vector<int> cells_;
  double cell_scale_;  // 1 / w
};

// Throws core::InputError unless 2 <= order <= control_count.
void check_order(int control_count, int order);

}  // namespace sightline::curves
