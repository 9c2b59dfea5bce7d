// Integrators on the harmonic oscillator x'' = -ω² x, against their linear theory.
#include <gouge/integrate/gear.hpp>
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
  const double wh_limit = pi / gouge::Gear5::min_steps_per_contact;  // ωΔt at 10 steps per π/ω
  CHECK(gear_spectral_radius(0.9 * wh_limit, 3.0 / 16.0) < 1.0);
  CHECK(gear_spectral_radius(1.1 * wh_limit, 3.0 / 16.0) > 1.0);
  // and the simulation agrees: 8 steps per contact duration (16 per period) grows
  CHECK(gear_energy_change_per_period(16, 3.0 / 16.0, 20) > 1e-4);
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
