#pragma once

#include <utility>

namespace sightline::fractals {

// The one recursion of every generator here: P_{k+1} = F(P_k). `step(state,
// level)` makes level `level + 1` from level `level`; iterate applies it
// `levels` times to `initial` and returns P_levels. The self-similar shapes
// (gasket, Koch curve, tree, deterministic IFS) and midpoint displacement are
// all written as such steps.
template <class State, class Step>
State iterate(State initial, int levels, Step step) {
  for (int level = 0; level < levels; ++level) initial = step(std::move(initial), level);
  return initial;
}

// The orbit of the self-squaring fractals: z_{k+1} = f(z_k) until `escaped(z)`
// or `limit` steps. Returns the number of steps taken (limit when z never
// escaped); `z` is left at the last point of the orbit.
template <class Z, class Step, class Escaped>
int iterate_until(Z& z, int limit, Step step, Escaped escaped) {
  int n = 0;
  while (n < limit && !escaped(z)) {
    z = step(z);
    ++n;
  }
  return n;
}

}  // namespace sightline::fractals
