#include "curves/knot_vector.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "core/input_error.h"

namespace sightline::curves {

void check_order(int control_count, int order) {
  if (order < 2) {
    throw core::InputError("order: order d = " + std::to_string(order) + " (degree " +
                           std::to_string(order - 1) +
                           ") is below 2; the order must satisfy 2 <= d <= n+1");
  }
  if (order > control_count) {
    throw core::InputError("order: order d = " + std::to_string(order) + " (degree " +
                           std::to_string(order - 1) + ") needs at least " + std::to_string(order) +
                           " control points, but " + std::to_string(control_count) +
                           " are given; the order must satisfy 2 <= d <= n+1");
  }
}

KnotVector::KnotVector(std::vector<double> knots, int order, KnotKind kind)
    : knots_(std::move(knots)), order_(order), kind_(kind) {
  const int n = control_count() - 1;
  first_span_ = order_ - 1;
  while (first_span_ < n && knots_[first_span_] == knots_[first_span_ + 1]) ++first_span_;
  last_span_ = n;
  while (last_span_ > order_ - 1 && knots_[last_span_] == knots_[last_span_ + 1]) --last_span_;
  const double a = knots_[first_span_];
  const double b = knots_[last_span_ + 1];
  const int cells = last_span_ - first_span_ + 1;
  cell_scale_ = cells / (b - a);
  cells_.resize(cells);
  for (int c = 0; c < cells; ++c) cells_[c] = search(a + c / cell_scale_);
}

int KnotVector::search(double u) const {
  // The last j in [first_span_, last_span_] with u_j <= u.
  const auto begin = knots_.begin() + first_span_;
  const auto end = knots_.begin() + last_span_ + 1;
  const int j = static_cast<int>(std::upper_bound(begin, end, u) - knots_.begin()) - 1;
  return std::clamp(j, first_span_, last_span_);
}

KnotVector KnotVector::periodic(int control_count, int order) {
  check_order(control_count, order);
  std::vector<double> knots(control_count + order);
  for (std::size_t j = 0; j < knots.size(); ++j) knots[j] = static_cast<double>(j);
  return KnotVector(std::move(knots), order, KnotKind::periodic);
}

KnotVector KnotVector::open(int control_count, int order) {
  check_order(control_count, order);
  const int n = control_count - 1;
  const int d = order;
  std::vector<double> knots(n + d + 1);
  for (int j = 0; j <= n + d; ++j) {
    knots[j] = j < d ? 0.0 : (j <= n ? j - d + 1 : n - d + 2);
  }
  return KnotVector(std::move(knots), order, KnotKind::open);
}

KnotVector KnotVector::nonuniform(std::vector<double> knots, int control_count, int order) {
  check_order(control_count, order);
  const std::size_t expected = static_cast<std::size_t>(control_count) + order;
  if (knots.size() != expected) {
    throw core::InputError("knots: " + std::to_string(knots.size()) + " knots given; " +
                           std::to_string(control_count) + " control points of order " +
                           std::to_string(order) + " (degree " + std::to_string(order - 1) +
                           ") need n+d+1 = " + std::to_string(expected));
  }
  int run = 1;
  for (std::size_t j = 0; j < knots.size(); ++j) {
    const std::string field = "knots[" + std::to_string(j) + "]";
    if (!std::isfinite(knots[j])) {
      throw core::InputError(field + " = " + core::format_number(knots[j]) + " is not finite");
    }
    if (j == 0) continue;
    if (knots[j] < knots[j - 1]) {
      throw core::InputError(field + " = " + core::format_number(knots[j]) +
                             " is less than knots[" + std::to_string(j - 1) + "] = " +
                             core::format_number(knots[j - 1]) + "; knots must be non-decreasing");
    }
    run = knots[j] == knots[j - 1] ? run + 1 : 1;
    if (run > order) {
      throw core::InputError(field + " = " + core::format_number(knots[j]) + " is repeated " +
                             std::to_string(run) +
                             " times; a knot's multiplicity must not exceed " +
                             "the order d = " + std::to_string(order));
    }
  }
  const double start = knots[order - 1];
  const double end = knots[control_count];
  if (!(start < end)) {
    throw core::InputError("knots: the domain [u_" + std::to_string(order - 1) + ", u_" +
                           std::to_string(control_count) + "] = [" + core::format_number(start) +
                           ", " + core::format_number(end) +
                           "] is empty; it must have positive length");
  }
  return KnotVector(std::move(knots), order, KnotKind::nonuniform);
}

int KnotVector::find_span(double u) const {
  if (!(u > knots_[first_span_])) return first_span_;  // also NaN
  if (u >= knots_[last_span_ + 1]) return last_span_;
  // The span where u's cell starts, then a few steps right; a binary search
  // when rounding put the cell past u or the knots crowd into the cell.
  const double x = (u - knots_[first_span_]) * cell_scale_;
  const int last_cell = static_cast<int>(cells_.size()) - 1;
  int j = cells_[x < last_cell ? static_cast<int>(x) : last_cell];  // also inf, nan
  if (knots_[j] > u) return search(u);
  for (int step = 0; step < 8; ++step, ++j) {
    if (u < knots_[j + 1]) return j;
  }
  return search(u);
}

int KnotVector::multiplicity(double u) const {
  const auto range = std::equal_range(knots_.begin(), knots_.end(), u);
  return static_cast<int>(range.second - range.first);
}

}  // namespace sightline::curves
