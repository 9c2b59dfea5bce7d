// The default contact law: damping relations, Coulomb limit, history, antisymmetry.
#include <gouge/contact/default_law.hpp>
#include <gouge/contact/pair.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using gouge::ContactInput;
using gouge::Vec2;

TEST_CASE("damping rate and restitution are inverse", "[contact][damping]") {
  for (const double eps : {0.05, 0.5, 0.9, 0.9875, 1.0}) {
    const double nu = gouge::damping_rate_from_restitution(eps, 400.0, 5.0);
    CHECK(gouge::restitution_from_damping_rate(nu, 400.0, 5.0) == Approx(eps).epsilon(1e-12));
  }
  CHECK(gouge::damping_rate_from_restitution(1.0, 400.0, 5.0) == 0.0);
  CHECK(gouge::restitution_from_damping_rate(1e6, 400.0, 5.0) == 0.0);  // overdamped
  CHECK_THROWS_AS(gouge::damping_rate_from_restitution(0.0, 400.0, 5.0), std::invalid_argument);
  CHECK_THROWS_AS(gouge::damping_rate_from_restitution(1.1, 400.0, 5.0), std::invalid_argument);
}

TEST_CASE("the paper's eps_t/eps_n = 1.0053 is consistent with nu_t/nu_n = kt/kn", "[contact][damping]") {
  const double kn = 400.0, kt = kn / 3.0, m_eff = 5.0;
  const double nu_n = gouge::damping_rate_from_restitution(0.9875, kn, m_eff);
  // forward: ε_t from ν_t = ν_n k_t/k_n
  const double eps_t = gouge::restitution_from_damping_rate(nu_n * kt / kn, kt, m_eff);
  CHECK(eps_t / 0.9875 == Approx(1.0053).epsilon(1e-4));
  // backward: ν_t from ε_t = 1.0053 ε_n
  const double nu_t = gouge::damping_rate_from_restitution(1.0053 * 0.9875, kt, m_eff);
  CHECK(nu_t / nu_n == Approx(1.0 / 3.0).epsilon(0.01));
  // and the resolved parameters of the literal preset agree
  const auto rates = gouge::resolve_damping(gouge::MaterialParameters::paper_literal(), m_eff);
  CHECK(rates.nu_t / rates.nu_n == Approx(nu_t / nu_n).epsilon(1e-12));
  // the default derives ν_t = ν_n k_t/k_n exactly
  const auto def = gouge::resolve_damping(gouge::MaterialParameters{}, m_eff);
  CHECK(def.nu_t == Approx(def.nu_n / 3.0).epsilon(1e-15));
}

TEST_CASE("resolve_damping names the offending key", "[contact][damping]") {
  gouge::MaterialParameters p;
  p.kn = -1;
  CHECK_THROWS_WITH(gouge::resolve_damping(p, 1.0), Catch::Contains("material.kn"));
  p = {};
  p.restitution_n = 0.0;
  CHECK_THROWS_WITH(gouge::resolve_damping(p, 1.0), Catch::Contains("material.restitution_n"));
  p = {};
  p.damping = gouge::Damping::rate;  // ν_n given directly: restitution_n unused
  p.damping_n = 2.5;
  CHECK(gouge::resolve_damping(p, 1.0).nu_n == 2.5);
}

namespace {
ContactInput input(double delta, double vn, double vt) {
  ContactInput in;
  in.delta = delta;
  in.area = delta;
  in.length = 1.0;
  in.vn = vn;
  in.vt = vt;
  in.m_eff = 2.0;
  in.dt = 0.01;
  return in;
}
}  // namespace

TEST_CASE("normal force: spring, dashpot, never attractive", "[contact][law]") {
  gouge::DefaultLaw law;
  law.normal = {400.0, 3.0};
  law.tangential = {400.0 / 3.0, 0.0, 0.5};
  auto r = law.evaluate(input(0.01, 0.0, 0.0), {});
  CHECK(r.fn == Approx(-4.0));
  CHECK(r.energy == Approx(0.5 * 400.0 * 1e-4));
  r = law.evaluate(input(0.01, 0.1, 0.0), {});  // approaching: more repulsion
  CHECK(r.fn == Approx(-4.0 - 2.0 * 3.0 * 0.1));
  r = law.evaluate(input(0.01, -1.0, 0.0), {});  // separating fast: dashpot would pull, clipped
  CHECK(r.fn == 0.0);
}

TEST_CASE("tangential spring sticks, then slides at mu|fn| with xi held", "[contact][law]") {
  gouge::DefaultLaw law;
  law.normal = {400.0, 0.0};
  law.tangential = {100.0, 0.0, 0.5};
  const double vt = 0.1;  // i moves along +t relative to j
  gouge::DefaultLaw::History h;
  double xi_at_slip = 0.0;
  int sliding_steps = 0;
  for (int s = 0; s < 200; ++s) {
    const auto r = law.evaluate(input(0.01, 0.0, vt), h);  // |fn| = 4, limit 2, ξ_slip = 0.02
    if (!r.sliding) {
      CHECK(r.ft == Approx(-100.0 * r.history.xi));
      CHECK(std::abs(r.ft) <= 2.0);
    } else {
      if (sliding_steps++ == 0) xi_at_slip = h.xi;
      CHECK(r.ft == Approx(-2.0));
      CHECK(r.history.xi == xi_at_slip);  // held
    }
    h = r.history;
  }
  CHECK(sliding_steps > 150);
  CHECK(xi_at_slip == Approx(0.02).margin(1e-3 + 1e-9));
  // reversing the motion unloads the spring at once
  const auto back = law.evaluate(input(0.01, 0.0, -vt), h);
  CHECK_FALSE(back.sliding);
  CHECK(std::abs(back.history.xi) < std::abs(h.xi));
  // frictionless: no tangential force, ξ stays 0
  law.tangential.mu = 0.0;
  const auto r0 = law.evaluate(input(0.01, 0.0, vt), {});
  CHECK(r0.ft == 0.0);
  CHECK(r0.history.xi == 0.0);
}

TEST_CASE("pair loads obey Newton's third law with zero net torque", "[contact][pair]") {
  gouge::DefaultLaw law = gouge::make_default_law({}, 5.0);
  gouge::ContactGeometry g;
  g.point = {0.3, 1.1};
  g.normal = Vec2(1.0, 2.0).normalized();
  g.length = 0.7;
  g.area = 0.01;
  const gouge::BodyMotion bi{{-0.2, 0.9}, {0.3, -0.1}, 0.7};
  const gouge::BodyMotion bj{{0.8, 1.5}, {-0.2, 0.05}, -0.4};
  const auto in = gouge::contact_input(g, bi, bj, 5.0, 0.005);
  CHECK(in.delta == Approx(0.01 / 0.7));
  gouge::DefaultLaw::History h{0.002};
  const auto r = law.evaluate(in, h);
  const auto l = gouge::pair_loads(r, g, bi.x, bj.x);
  const Vec2 fj = -l.force_i;
  CHECK((l.force_i + fj).norm() == 0.0);
  const double total = gouge::cross(bi.x, l.force_i) + l.torque_i + gouge::cross(bj.x, fj) + l.torque_j;
  CHECK(std::abs(total) < 1e-14 * (1.0 + l.force_i.norm()));
  // relative velocity sign: i moving towards j along n gives vn > 0
  const gouge::BodyMotion still_j{bj.x, Vec2::Zero(), 0.0};
  const gouge::BodyMotion push_i{bi.x, g.normal, 0.0};
  CHECK(gouge::contact_input(g, push_i, still_j, 1.0, 0.01).vn == Approx(1.0));
}
