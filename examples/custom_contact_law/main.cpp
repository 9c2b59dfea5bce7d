// A user's own contact law, plugged into gouge::Simulation without touching the library.
//
// The law keeps the paper's tangential part (spring, dashpot, Coulomb limit) and replaces the
// normal part by a cohesive one: besides the spring-dashpot repulsion, an overlapping pair
// attracts with a force proportional to the contact length, c |S| (c in N/m per m of contact).
// Two squares that meet slowly bounce apart with the default law and stay stuck with cohesion.
//
//   custom_contact_law            prints the separation speed after the collision for both laws
#include <gouge/contact/default_law.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>

#include <cmath>
#include <cstdio>

namespace {

/// Normal part with cohesion: f_n = min(0, −k_n δ − m_eff ν_n v_n) + c |S|.
/// Any type with force(in) and energy(in) can be the normal part of gouge::ComposedLaw.
struct CohesiveNormal {
  double kn = 400.0;       ///< N/m
  double nu_n = 0.0;       ///< 1/s
  double cohesion = 10.0;  ///< c (N/m per m of contact line)

  [[nodiscard]] double force(const gouge::ContactInput& in) const noexcept {
    const double repulsion = -kn * in.delta - in.m_eff * nu_n * in.vn;
    return (repulsion < 0.0 ? repulsion : 0.0) + cohesion * in.length;
  }
  [[nodiscard]] double energy(const gouge::ContactInput& in) const noexcept {
    return 0.5 * kn * in.delta * in.delta;
  }
};

/// The user's law: composed at compile time from the cohesive normal part and the library's
/// tangential part; it satisfies gouge::ContactLaw, so Simulation accepts it.
using CohesiveLaw = gouge::ComposedLaw<CohesiveNormal, gouge::CoulombSpringDashpotTangential>;
static_assert(gouge::ContactLaw<CohesiveLaw>);

gouge::geometry::Polygon square(double cx, double cy) {
  gouge::geometry::Polygon p;
  p.push_back({cx - 0.5, cy - 0.5});
  p.push_back({cx + 0.5, cy - 0.5});
  p.push_back({cx + 0.5, cy + 0.5});
  p.push_back({cx - 0.5, cy + 0.5});
  return p;
}

/// Two unit squares approaching at ±v; returns their relative speed after 20 s.
template <class Sim>
double separation_speed(Sim&& sim, double v) {
  sim.set_velocity(0, {v, 0.0}, 0.0);
  sim.set_velocity(1, {-v, 0.0}, 0.0);
  sim.run(4000);
  return sim.velocity(1).x() - sim.velocity(0).x();
}

}  // namespace

int main() {
  gouge::sample::Sample s;
  s.width = 40.0;
  s.height = 4.0;
  s.cells.push_back(square(10.0, 2.0));
  s.cells.push_back(square(11.1, 2.0));
  s.kinds = {gouge::sample::Kind::bulk, gouge::sample::Kind::bulk};

  gouge::SimulationParameters p;
  p.material.restitution_n = 0.5;
  const double m_eff = 0.5 * gouge::mean_bulk_mass(s, p.density);
  const double v = 0.02;

  // the library's default law
  gouge::Simulation<> plain(s, p);
  const double plain_speed = separation_speed(plain, v);

  // the user's law: same stiffness, damping and friction, plus cohesion
  const gouge::DefaultLaw base = gouge::make_default_law(p.material, m_eff);
  CohesiveLaw cohesive;
  cohesive.normal = {base.normal.kn, base.normal.nu_n, 10.0};
  cohesive.tangential = base.tangential;
  gouge::Simulation<CohesiveLaw, gouge::Gear5> sticky(s, p, cohesive);
  const double sticky_speed = separation_speed(sticky, v);

  double depth = 0;
  sticky.for_each_contact([&](const gouge::ContactView& c) { depth = c.delta; });

  std::printf("approach speed                 %.4f m/s\n", 2 * v);
  std::printf("default law:  separation speed %.4f m/s (bounces)\n", plain_speed);
  std::printf("cohesive law: separation speed %.4f m/s, overlap depth %.4f m (stuck; c/k_n = %.4f m)\n",
              sticky_speed, depth, cohesive.normal.cohesion / cohesive.normal.kn);
  return plain_speed > 0.0 && std::abs(sticky_speed) < 1e-3 ? 0 : 1;
}
