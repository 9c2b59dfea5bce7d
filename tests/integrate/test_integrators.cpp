// Integrators on the harmonic oscillator x'' = -ω² x, against their linear theory.
#include <gouge/integrate/gear.hpp>
#include <gouge/integrate/time_step.hpp>
#include <gouge/integrate/verlet.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

namespace {

constexpr double pi = std::numbers::pi;

/// Spectral radius of one Gear step for the oscillator (ωΔt = wh): the linear theory.
double gear_spectral_radius(double wh, double c0) {
  const gouge::Gear5 g(1, 1.0, {c0});
  Eigen::Matrix<double, 6, 6> pascal = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 6; ++i) {
    double binom = 1.0;  // C(j, i) built along the row
    for (int j = i; j < 6; ++j) {
      pascal(i, j) = binom;
      binom = binom * (j + 1) / (j + 1 - i);
    }
  }
  Eigen::Matrix<double, 6, 1> c;
  Eigen::Matrix<double, 1, 6> e = Eigen::Matrix<double, 1, 6>::Zero();
  for (int d = 0; d < 6; ++d) c(d) = g.coefficients()[static_cast<std::size_t>(d)];
  e(0) = -0.5 * wh * wh;
  e(2) = -1.0;
  const Eigen::Matrix<double, 6, 6> step =
      (Eigen::Matrix<double, 6, 6>::Identity() + c * e) * pascal;
  return step.eigenvalues().cwiseAbs().maxCoeff();
}

/// Relative energy change per period of a simulated Gear oscillator, n steps per period.
double gear_energy_change_per_period(int n, double c0, int periods) {
  const double omega = 1.0;
  const double dt = 2.0 * pi / (omega * n);
  gouge::Gear5 g(1, dt, {c0});
  g.set_derivatives(0, {1.0, 0.0, -1.0, 0.0, 1.0, 0.0});  // x = cos t
  auto energy = [&] { return 0.5 * g.velocity(0) * g.velocity(0) + 0.5 * g.position(0) * g.position(0); };
  const double e0 = energy();
  double acc = 0.0;
  for (int s = 0; s < n * periods; ++s) {
    g.predict();
    acc = -omega * omega * g.position(0);
    g.correct(std::span<const double>(&acc, 1));
  }
  return std::pow(energy() / e0, 1.0 / periods) - 1.0;
}

}  // namespace

TEST_CASE("Gear5 energy change per period matches the amplification matrix", "[integrate][gear]") {
  for (const double c0 : {3.0 / 16.0, 3.0 / 20.0}) {
    for (const int n : {30, 40, 60, 100}) {
      const double theory = std::pow(gear_spectral_radius(2.0 * pi / n, c0), 2.0 * n) - 1.0;
      const double measured = gear_energy_change_per_period(n, c0, 200);
      INFO("c0 = " << c0 << ", steps per period = " << n << ", theory " << theory << ", measured "
                   << measured);
      CHECK(measured == Approx(theory).epsilon(0.03).margin(1e-9));
    }
  }
}

TEST_CASE("Gear5 reproduces the published numbers of the model notes", "[integrate][gear]") {
  CHECK(gear_energy_change_per_period(30, 3.0 / 16.0, 200) == Approx(-2.5e-5).epsilon(0.03));
  CHECK(gear_energy_change_per_period(30, 3.0 / 20.0, 200) == Approx(1.6e-5).epsilon(0.05));
  for (const int n : {60, 80, 120, 200}) {
    CHECK(std::abs(gear_energy_change_per_period(n, 3.0 / 16.0, 50)) < 2e-6);
    CHECK(std::abs(gear_energy_change_per_period(n, 3.0 / 20.0, 50)) < 2e-6);
  }
}

TEST_CASE("Gear5 (c0 = 3/16) amplifies below 10 steps per contact duration", "[integrate][gear]") {
  const double wh_limit = pi / 10.0;  // ωΔt at 10 steps per π/ω
  CHECK(gear_spectral_radius(0.9 * wh_limit, 3.0 / 16.0) < 1.0);
  CHECK(gear_spectral_radius(1.1 * wh_limit, 3.0 / 16.0) > 1.0);
  // the time-step rule's boundary is the same number, from Gear5::amplification()
  CHECK(gouge::stability_boundary<gouge::Gear5>(0.0) == Approx(0.3130).epsilon(2e-3));
  // and the simulation agrees: 8 steps per contact duration (16 per period) grows
  CHECK(gear_energy_change_per_period(16, 3.0 / 16.0, 20) > 1e-4);
}

TEST_CASE("Gear5::amplification is the matrix of the test's own construction", "[integrate][gear]") {
  for (const double h : {0.05, 0.2, 0.3}) {
    const Eigen::MatrixXd m = gouge::Gear5::amplification(h, 0.0, {.gear_c0 = 3.0 / 16.0});
    CHECK(m.eigenvalues().cwiseAbs().maxCoeff() == Approx(gear_spectral_radius(h, 3.0 / 16.0)).epsilon(1e-9));
  }
}

TEST_CASE("damping shrinks Gear's stability boundary far more than Verlet's", "[integrate][time_step]") {
  // largest stable ωΔt at damping ratio ζ (spectral radius of the one-step map ≤ 1)
  CHECK(gouge::stability_boundary<gouge::Gear5>(0.5) == Approx(0.1570).epsilon(3e-3));
  CHECK(gouge::stability_boundary<gouge::Gear5>(1.0) == Approx(0.0809).epsilon(3e-3));
  CHECK(gouge::stability_boundary<gouge::VelocityVerlet>(0.0) == Approx(2.0).epsilon(2e-3));
  CHECK(gouge::stability_boundary<gouge::VelocityVerlet>(0.5) == Approx(0.8285).epsilon(3e-3));
  // the boundary is where a damped oscillator integrated step by step stops decaying
  const auto grows = [](double h, double zeta) {
    gouge::VelocityVerlet v(1, 1.0);
    v.set(0, 1.0, 0.0);
    std::array<double, 1> a{};
    for (int s = 0; s < 400; ++s) {
      v.predict();
      a[0] = -h * h * v.position(0) - 2.0 * zeta * h * v.velocity(0);
      v.correct(a);
    }
    return std::abs(v.position(0)) + std::abs(v.velocity(0)) > 1.0;
  };
  const double b = gouge::stability_boundary<gouge::VelocityVerlet>(0.5);
  CHECK_FALSE(grows(0.95 * b, 0.5));
  CHECK(grows(1.05 * b, 0.5));
}

TEST_CASE("the time-step rule includes rotation and the dashpot", "[integrate][time_step]") {
  // one bulk unit square: m = 1, I = 1/6, lever arm √2/2: the contact point is 4× lighter
  const std::array<double, 2> m{1.0, 1.0}, inertia{1.0 / 6.0, 1.0 / 6.0}, r{std::sqrt(0.5), std::sqrt(0.5)};
  const std::array<unsigned char, 2> bulk{1, 1};
  const gouge::ContactMasses cm = gouge::lightest_contact(m, inertia, r, bulk);
  CHECK(cm.m_eff == Approx(0.5));
  CHECK(cm.m_point == Approx(0.125));
  CHECK(cm.damping_gain == Approx(4.0));
  const gouge::TimeStepLimit undamped = gouge::time_step_limit<gouge::VelocityVerlet>({400.0, 0.0, true}, cm);
  CHECK(undamped.omega == Approx(std::sqrt(400.0 / 0.125)));
  CHECK(undamped.max_dt == Approx(gouge::time_step_safety * 2.0 / undamped.omega).epsilon(2e-3));
  // an overdamped dashpot: the rate γ = ν·gain sets the step, not the spring
  const gouge::TimeStepLimit overdamped = gouge::time_step_limit<gouge::VelocityVerlet>({400.0, 1000.0, true}, cm);
  CHECK(overdamped.damping_ratio > 1.0);
  CHECK(overdamped.max_dt < 0.2 * undamped.max_dt);
  // a law that states no bound is not checked
  CHECK_FALSE(gouge::time_step_limit<gouge::Gear5>(gouge::StiffnessBound::unstated(), cm).checked);
}

TEST_CASE("Gear5 keeps a driven DOF on its imposed line", "[integrate][gear]") {
  gouge::Gear5 g(2, 0.01);
  g.set(1, 2.0, 0.5);
  const std::array<double, 2> acc{0.0, 0.0};
  for (int s = 0; s < 100; ++s) {
    g.predict();
    g.correct(acc);
  }
  CHECK(g.position(1) == Approx(2.0 + 0.5 * 1.0).epsilon(1e-13));
  CHECK(g.velocity(1) == Approx(0.5).epsilon(1e-13));
  CHECK(g.position(0) == 0.0);
}

TEST_CASE("Velocity Verlet conserves the discrete oscillator invariant up to ωΔt = 2",
          "[integrate][verlet]") {
  // For velocity Verlet on x'' = -ω² x, H = ½v² + ½ω²x²(1 − ω²Δt²/4) is exactly invariant.
  for (const double wh : {0.05, 0.5, 1.0, 1.9}) {
    const double omega = 2.0;
    const double dt = wh / omega;
    gouge::VelocityVerlet vv(1, dt);
    vv.set(0, 1.0, 0.3);
    vv.set_acceleration(0, -omega * omega * 1.0);
    auto invariant = [&] {
      const double x = vv.position(0), v = vv.velocity(0);
      return 0.5 * v * v + 0.5 * omega * omega * x * x * (1.0 - 0.25 * wh * wh);
    };
    const double h0 = invariant();
    double worst = 0.0;
    for (int s = 0; s < 20000; ++s) {
      vv.predict();
      const double a = -omega * omega * vv.position(0);
      vv.correct(std::span<const double>(&a, 1));
      worst = std::max(worst, std::abs(invariant() / h0 - 1.0));
    }
    INFO("ωΔt = " << wh);
    CHECK(worst < 1e-11);
  }
  // beyond ωΔt = 2 it is unstable
  gouge::VelocityVerlet vv(1, 1.05);
  vv.set(0, 1.0, 0.0);
  vv.set_acceleration(0, -4.0);
  for (int s = 0; s < 200; ++s) {
    vv.predict();
    const double a = -4.0 * vv.position(0);
    vv.correct(std::span<const double>(&a, 1));
  }
  CHECK(std::abs(vv.position(0)) > 1e3);
}

TEST_CASE("Integrators reject a non-positive time step", "[integrate]") {
  CHECK_THROWS_AS(gouge::Gear5(1, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(gouge::VelocityVerlet(1, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(gouge::Gear5(1, 0.1, {1.5}), std::invalid_argument);
}
