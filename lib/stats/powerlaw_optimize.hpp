#pragma once
// Private (power-law estimators): small derivative-free optimisers and root finders (no Boost, no allocation).
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace gouge::stats::detail {

/// Root of a continuous f on [a, b] with f(a), f(b) of opposite signs (Brent's method).
template <class F>
double find_root(F&& f, double a, double b, double fa, double fb, double tolerance = 1e-14) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb > 0.0) == (fc > 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2.0 * 1e-16 * std::abs(b) + 0.5 * tolerance;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qq = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q; else p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

/// Maximiser of a unimodal f on [a, b] by golden-section search.
template <class F>
double maximize_golden(F&& f, double a, double b, double tolerance = 1e-12) {
  constexpr double g = 0.6180339887498949;
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  while (b - a > tolerance * (1.0 + std::abs(a) + std::abs(b))) {
    if (f1 < f2) {
      a = x1; x1 = x2; f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(x2);
    } else {
      b = x2; x2 = x1; f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(x1);
    }
  }
  return 0.5 * (a + b);
}

/// Maximiser of f(x, y) by Nelder-Mead from `start` with initial steps `step`. NaN values count
/// as −∞, so infeasible points are simply rejected.
template <class F>
std::pair<std::array<double, 2>, double> maximize_nelder_mead(F&& f, std::array<double, 2> start,
                                                              std::array<double, 2> step, int max_evaluations = 4000) {
  using P = std::array<double, 2>;
  auto value = [&](const P& p) {
    const double v = f(p[0], p[1]);
    return std::isnan(v) ? -HUGE_VAL : v;
  };
  std::array<P, 3> x = {start, P{start[0] + step[0], start[1]}, P{start[0], start[1] + step[1]}};
  std::array<double, 3> v = {value(x[0]), value(x[1]), value(x[2])};
  int evaluations = 3;
  while (evaluations < max_evaluations) {
    // Order best (largest) first.
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2 - i; ++j)
        if (v[static_cast<std::size_t>(j)] < v[static_cast<std::size_t>(j + 1)]) {
          std::swap(v[static_cast<std::size_t>(j)], v[static_cast<std::size_t>(j + 1)]);
          std::swap(x[static_cast<std::size_t>(j)], x[static_cast<std::size_t>(j + 1)]);
        }
    const double spread = std::abs(v[0] - v[2]);
    const double size = std::max(std::abs(x[0][0] - x[2][0]) + std::abs(x[0][1] - x[2][1]),
                                 std::abs(x[0][0] - x[1][0]) + std::abs(x[0][1] - x[1][1]));
    if (spread <= 1e-13 * (1.0 + std::abs(v[0])) && size < 1e-9) break;
    const P centre = {0.5 * (x[0][0] + x[1][0]), 0.5 * (x[0][1] + x[1][1])};
    auto along = [&](double t) { return P{centre[0] + t * (x[2][0] - centre[0]), centre[1] + t * (x[2][1] - centre[1])}; };
    const P reflected = along(-1.0);
    const double vr = value(reflected);
    ++evaluations;
    if (vr > v[0]) {
      const P expanded = along(-2.0);
      const double ve = value(expanded);
      ++evaluations;
      if (ve > vr) { x[2] = expanded; v[2] = ve; } else { x[2] = reflected; v[2] = vr; }
    } else if (vr > v[1]) {
      x[2] = reflected;
      v[2] = vr;
    } else {
      const P contracted = vr > v[2] ? along(-0.5) : along(0.5);
      const double vc = value(contracted);
      ++evaluations;
      if (vc > std::max(vr, v[2])) {
        x[2] = contracted;
        v[2] = vc;
      } else {
        for (std::size_t i = 1; i < 3; ++i) {
          x[i] = {0.5 * (x[0][0] + x[i][0]), 0.5 * (x[0][1] + x[i][1])};
          v[i] = value(x[i]);
        }
        evaluations += 2;
      }
    }
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (v[i] > v[best]) best = i;
  return {x[best], v[best]};
}

}  // namespace gouge::stats::detail
