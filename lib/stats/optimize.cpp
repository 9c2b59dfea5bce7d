#include "gouge/stats/optimize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace gouge::stats {
namespace {

double safe(const Objective& f, const Eigen::VectorXd& x, std::size_t& count) {
  ++count;
  const double v = f(x);
  return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
}

// One Nelder-Mead run from a fresh axis-aligned simplex around x0.
Minimum run(const Objective& f, const Eigen::VectorXd& x0, const NelderMeadOptions& o, std::size_t budget) {
  const auto n = static_cast<std::size_t>(x0.size());
  const auto ni = static_cast<Eigen::Index>(n);
  std::vector<Eigen::VectorXd> p(n + 1, x0);
  std::vector<double> v(n + 1);
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) p[i + 1](static_cast<Eigen::Index>(i)) += o.initial_step;
  for (std::size_t i = 0; i <= n; ++i) v[i] = safe(f, p[i], count);
  std::vector<std::size_t> order(n + 1);
  bool converged = false;
  while (count < budget) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::ranges::stable_sort(order, [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    const std::size_t best = order.front(), worst = order.back(), second = order[n - 1];
    double size = 0.0;
    for (std::size_t i = 0; i <= n; ++i) size = std::max(size, (p[i] - p[best]).lpNorm<Eigen::Infinity>());
    if (std::isfinite(v[worst]) && v[worst] - v[best] <= o.f_tolerance * (std::abs(v[best]) + 1e-10) &&
        size <= o.x_tolerance) {
      converged = true;
      break;
    }
    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(ni);
    for (std::size_t i = 0; i <= n; ++i)
      if (i != worst) centroid += p[i];
    centroid /= static_cast<double>(n);
    const Eigen::VectorXd xr = centroid + (centroid - p[worst]);
    const double fr = safe(f, xr, count);
    if (fr < v[best]) {
      const Eigen::VectorXd xe = centroid + 2.0 * (centroid - p[worst]);
      const double fe = safe(f, xe, count);
      if (fe < fr) p[worst] = xe, v[worst] = fe;
      else p[worst] = xr, v[worst] = fr;
    } else if (fr < v[second]) {
      p[worst] = xr, v[worst] = fr;
    } else {
      const bool outside = fr < v[worst];
      const Eigen::VectorXd xc = outside ? Eigen::VectorXd(centroid + 0.5 * (xr - centroid))
                                         : Eigen::VectorXd(centroid + 0.5 * (p[worst] - centroid));
      const double fc = safe(f, xc, count);
      if (fc < (outside ? fr : v[worst])) {
        p[worst] = xc, v[worst] = fc;
      } else {  // shrink towards the best point
        for (std::size_t i = 0; i <= n; ++i)
          if (i != best) p[i] = p[best] + 0.5 * (p[i] - p[best]), v[i] = safe(f, p[i], count);
      }
    }
  }
  const auto it = std::ranges::min_element(v);
  const auto k = static_cast<std::size_t>(it - v.begin());
  return {p[k], v[k], count, converged};
}

}  // namespace

Minimum nelder_mead(const Objective& f, const Eigen::VectorXd& x0, const NelderMeadOptions& o) {
  Minimum m = run(f, x0, o, o.max_evaluations);
  for (int r = 0; r < o.restarts && m.evaluations < o.max_evaluations; ++r) {
    NelderMeadOptions again = o;
    again.initial_step = o.initial_step * 0.1;
    const Minimum next = run(f, m.x, again, o.max_evaluations - m.evaluations);
    const bool improved = next.f < m.f;
    const std::size_t used = m.evaluations + next.evaluations;
    if (improved) m = next;
    m.evaluations = used;
    m.converged = next.converged;
    if (!improved) break;
  }
  return m;
}

Eigen::MatrixXd numeric_hessian(const Objective& f, const Eigen::VectorXd& x, double step) {
  const Eigen::Index n = x.size();
  Eigen::VectorXd h(n);
  for (Eigen::Index i = 0; i < n; ++i) h(i) = step * std::max(std::abs(x(i)), 1.0);
  Eigen::MatrixXd H(n, n);
  const double f0 = f(x);
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::VectorXd a = x, b = x;
    a(i) += h(i), b(i) -= h(i);
    H(i, i) = (f(a) - 2.0 * f0 + f(b)) / (h(i) * h(i));
    for (Eigen::Index j = 0; j < i; ++j) {
      Eigen::VectorXd pp = x, pm = x, mp = x, mm = x;
      pp(i) += h(i), pp(j) += h(j);
      pm(i) += h(i), pm(j) -= h(j);
      mp(i) -= h(i), mp(j) += h(j);
      mm(i) -= h(i), mm(j) -= h(j);
      H(i, j) = H(j, i) = (f(pp) - f(pm) - f(mp) + f(mm)) / (4.0 * h(i) * h(j));
    }
  }
  return H;
}

Eigen::VectorXd numeric_gradient(const Objective& f, const Eigen::VectorXd& x, double step) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double h = step * std::max(std::abs(x(i)), 1.0);
    Eigen::VectorXd a = x, b = x;
    a(i) += h, b(i) -= h;
    g(i) = (f(a) - f(b)) / (2.0 * h);
  }
  return g;
}

}  // namespace gouge::stats
