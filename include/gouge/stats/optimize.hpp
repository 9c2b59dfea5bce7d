#pragma once
/// \file
/// Small deterministic derivative-free optimisation for the likelihood fits: Nelder-Mead
/// simplex minimisation and the central-difference Hessian used for standard errors.

#include <cstddef>
#include <functional>

#include <Eigen/Dense>

namespace gouge::stats {

/// A function to minimise; it may return +inf or NaN for points outside its domain
/// (both are treated as +inf).
using Objective = std::function<double(const Eigen::VectorXd&)>;

/// Options of nelder_mead.
struct NelderMeadOptions {
  double initial_step = 0.1;         ///< simplex edge along each axis (absolute, per coordinate)
  double f_tolerance = 1e-10;        ///< stop when max |f_i − f_best| ≤ f_tolerance·(|f_best| + 1e-10)
  double x_tolerance = 1e-9;         ///< ... and the simplex is smaller than this (max norm)
  std::size_t max_evaluations = 20000; ///< hard limit on function evaluations
  int restarts = 2;                  ///< restarts from the best point with a fresh simplex
};

/// Result of a minimisation.
struct Minimum {
  Eigen::VectorXd x;             ///< best point
  double f = 0.0;                ///< function value there
  std::size_t evaluations = 0;   ///< function evaluations used
  bool converged = false;        ///< tolerances met before max_evaluations
};

/// Minimises f from x0 with the Nelder-Mead simplex (standard coefficients 1, 2, 1/2, 1/2),
/// restarting from the best point to escape premature collapse. Deterministic.
[[nodiscard]] Minimum nelder_mead(const Objective& f, const Eigen::VectorXd& x0, const NelderMeadOptions& options = {});

/// Central-difference Hessian of f at x with relative steps h_i = step·max(|x_i|, 1).
[[nodiscard]] Eigen::MatrixXd numeric_hessian(const Objective& f, const Eigen::VectorXd& x, double step = 1e-4);

/// Central-difference gradient of f at x with steps as numeric_hessian.
[[nodiscard]] Eigen::VectorXd numeric_gradient(const Objective& f, const Eigen::VectorXd& x, double step = 1e-6);

}  // namespace gouge::stats
