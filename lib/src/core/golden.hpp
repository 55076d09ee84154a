#pragma once
// Private helper: golden-section search for the maximum of a unimodal f on [a, b].
#include <cmath>

namespace ktc::detail {

struct Maximum {
  double x, f;
  long evaluations;
};

/// Reuses one interior value per step; stops when the bracket is below rel·b or after max_steps.
template <class F>
Maximum golden_maximum(F&& f, double a, double b, double rel = 1e-15, int max_steps = 100) {
  constexpr double g = 0.6180339887498949;
  double c1 = b - g * (b - a), c2 = a + g * (b - a);
  double f1 = f(c1), f2 = f(c2);
  long n = 2;
  for (int k = 0; k < max_steps && b - a > rel * std::abs(b); ++k, ++n) {
    if (f1 > f2) {
      b = c2, c2 = c1, f2 = f1, c1 = b - g * (b - a), f1 = f(c1);
    } else {
      a = c1, c1 = c2, f1 = f2, c2 = a + g * (b - a), f2 = f(c2);
    }
  }
  return f1 > f2 ? Maximum{c1, f1, n} : Maximum{c2, f2, n};
}

}  // namespace ktc::detail
