// The simulation against analytic results: collisions, δ, Coulomb plateau, conservation laws,
// guards, determinism and exact checkpoints.
#include <gouge/io/archive.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

using gouge::Vec2;
using gouge::sample::Kind;
using gouge::sample::Sample;

namespace {

gouge::geometry::Polygon rectangle(double cx, double cy, double w, double h) {
  gouge::geometry::Polygon p;
  p.push_back({cx - w / 2, cy - h / 2});
  p.push_back({cx + w / 2, cy - h / 2});
  p.push_back({cx + w / 2, cy + h / 2});
  p.push_back({cx - w / 2, cy + h / 2});
  return p;
}

/// A square of side a centred at c, turned by 45°: a vertex points along ±x and ±y.
gouge::geometry::Polygon diamond(double cx, double cy, double a) {
  const double r = a / std::sqrt(2.0);
  gouge::geometry::Polygon p;
  p.push_back({cx, cy - r});
  p.push_back({cx + r, cy});
  p.push_back({cx, cy + r});
  p.push_back({cx - r, cy});
  return p;
}

/// Bit pattern hash (FNV-1a) of positions, velocities and spins.
template <class S>
std::uint64_t trajectory_hash(const S& sim, std::uint64_t h = 1469598103934665603ULL) {
  auto mix = [&](double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof v);
    for (int b = 0; b < 8; ++b) {
      h ^= (bits >> (8 * b)) & 0xFFU;
      h *= 1099511628211ULL;
    }
  };
  for (std::size_t k = 0; k < sim.size(); ++k) {
    mix(sim.position(k).x());
    mix(sim.position(k).y());
    mix(sim.rotation(k));
    mix(sim.velocity(k).x());
    mix(sim.velocity(k).y());
    mix(sim.angular_velocity(k));
  }
  return h;
}

/// Restitution of the linear spring-dashpot collision whose total force is clipped at zero:
/// the contact ends (force zero) when k δ + m ν δ' = 0, before δ = 0, so ε exceeds
/// exp(−πν/√(4ω0² − ν²)) for strong damping.
double clipped_restitution(double eps) {
  const double nu = gouge::damping_rate_from_restitution(eps, 1.0, 1.0);  // units ω0 = 1
  const double a = 0.5 * nu, wd = std::sqrt(1.0 - a * a);
  // δ(t) ∝ e^{−at} sin(ω_d t); clip when δ + ν δ' = 0: tan(ω_d t) = −ν ω_d/(1 − ν a)
  const double phase = std::numbers::pi - std::atan(nu * wd / (1.0 - nu * a));
  const double t = phase / wd;
  return -std::exp(-a * t) * (std::cos(phase) - a / wd * std::sin(phase));
}

struct Collision {
  double restitution;
  double duration;
};

/// Head-on collision of a 1 × 1 square with a 1.25 × 0.8 rectangle (same mass) along x.
template <class Integ>
Collision collide(double eps, double dt) {
  Sample s;
  s.width = 40.0;
  s.height = 4.0;
  s.cells.push_back(rectangle(10.0, 2.0, 1.0, 1.0));
  s.cells.push_back(rectangle(11.2, 2.0, 1.25, 0.8));
  s.kinds = {Kind::bulk, Kind::bulk};
  gouge::SimulationParameters p;
  p.dt = dt;
  p.material.restitution_n = eps;
  p.material.friction = 0.5;
  gouge::Simulation<gouge::DefaultLaw, Integ> sim(s, p);
  const double v0 = 0.1;
  sim.set_velocity(0, {v0, 0.0}, 0.0);
  sim.set_velocity(1, {-v0, 0.0}, 0.0);
  std::uint64_t first = 0, last = 0;
  for (int step = 0; step < 100000 && (first == 0 || last == 0); ++step) {
    sim.step();
    const bool touching = sim.observe().contacts > 0;
    if (touching && first == 0) first = sim.steps();
    if (!touching && first != 0) last = sim.steps();
  }
  REQUIRE(last > first);
  const double v_rel = sim.velocity(1).x() - sim.velocity(0).x();
  return {v_rel / (2 * v0), static_cast<double>(last - first) * dt};
}

}  // namespace

TEMPLATE_TEST_CASE("face-to-face collision: duration pi sqrt(m_eff/kn), restitution as configured",
                   "[sim][collision]", gouge::Gear5, gouge::VelocityVerlet) {
  const double m_eff = 0.5 * 10.0 * 1.0;  // two 1 m² bodies, ρ = 10 kg/m²
  const double t_c = std::numbers::pi * std::sqrt(m_eff / 400.0);
  const double dt = 0.001;  // 351 steps per contact: counting steps is accurate to 0.3%
  SECTION("no damping: elastic") {
    const Collision c = collide<TestType>(1.0, dt);
    CHECK(c.restitution == Approx(1.0).epsilon(0.01));
    CHECK(c.duration == Approx(t_c).epsilon(0.01));
  }
  SECTION("damped: the configured restitution") {
    for (const double eps : {0.9875, 0.9, 0.7, 0.5}) {
      const Collision c = collide<TestType>(eps, dt);
      INFO("configured eps_n = " << eps << ", clipped theory " << clipped_restitution(eps));
      CHECK(c.restitution == Approx(clipped_restitution(eps)).epsilon(0.002));
      if (eps >= 0.9) CHECK(c.restitution == Approx(eps).epsilon(0.01));
    }
  }
}

TEST_CASE("delta = depth for a flat contact and depth/2 for a vertex contact", "[sim][delta]") {
  for (const double d : {0.01, 0.03, 0.1}) {
    Sample s;
    s.width = 40.0;
    s.height = 4.0;
    s.cells.push_back(rectangle(10.0, 2.0, 1.0, 1.0));
    s.cells.push_back(rectangle(10.5 + 0.5 * 1.25 - d, 2.0, 1.25, 0.8));
    s.cells.push_back(diamond(20.0, 2.0, 1.0));
    s.cells.push_back(rectangle(20.0 + 1.0 / std::sqrt(2.0) + 0.5 - d, 2.0, 1.0, 2.0));
    s.kinds = {Kind::bulk, Kind::bulk, Kind::bulk, Kind::bulk};
    gouge::Simulation<> sim(s, {});
    sim.step();  // at rest: the first force evaluation sees the initial overlaps
    int seen = 0;
    sim.for_each_contact([&](const gouge::ContactView& c) {
      ++seen;
      if (c.i == 0) {
        CHECK(c.j == 1);
        CHECK(c.delta == Approx(d).epsilon(1e-6));
        CHECK(c.normal.x() == Approx(1.0));
        CHECK(c.fn == Approx(-400.0 * d).epsilon(1e-6));
      } else {
        CHECK(c.i == 2);
        CHECK(c.delta == Approx(d / 2).epsilon(1e-6));  // a vertex contact is half as stiff
      }
    });
    CHECK(seen == 2);
  }
}

TEST_CASE("block dragged over a fixed layer: tangential force plateaus at mu F_n, xi held",
          "[sim][friction]") {
  // The block is the top wall: driven horizontally at constant height, pressed 2 cm into a slab
  // that is the fixed bottom wall. One contact, F_n = k_n δ constant.
  for (const double mu : {0.5, 0.2}) {
    Sample s;
    s.width = 40.0;
    s.height = 3.0;
    s.cells.push_back(rectangle(10.0, 0.5, 16.0, 1.0));
    s.cells.push_back(rectangle(5.0, 1.48, 1.0, 1.0));
    s.kinds = {Kind::bottom_wall, Kind::top_wall};
    gouge::SimulationParameters p;
    p.material.friction = mu;
    p.wall_mode = gouge::WallMode::bottom_fixed;
    p.shear_rate = 0.01 / 0.98;  // top wall at 1 cm/s (gap 0.98 m)
    gouge::Simulation<> sim(s, p);
    double xi_slide = 0;
    int sliding_steps = 0;
    for (int step = 0; step < 2000; ++step) {
      sim.step();
      const auto o = sim.observe();
      REQUIRE(o.contacts == 1);
      CHECK(o.normal_force_top == Approx(400.0 * 0.02).epsilon(1e-9));
      sim.for_each_contact([&](const gouge::ContactView& c) {
        if (c.sliding) {
          if (sliding_steps++ == 0) xi_slide = c.xi;
          CHECK(c.xi == xi_slide);                                       // held
          CHECK(o.shear_force_top == Approx(mu * o.normal_force_top).epsilon(0.01));
        } else {
          CHECK(std::abs(c.ft) <= mu * std::abs(c.fn) * (1 + 1e-12));
        }
      });
    }
    CHECK(sliding_steps > 1000);  // the spring loads in μ F_n/(k_t v) ≈ 60-150 steps
  }
}

TEST_CASE("momentum is conserved in a periodic box without walls", "[sim][conservation]") {
  gouge::sample::SampleOptions so;
  so.nx = 8;
  so.ny = 5;
  so.seed = 3;
  Sample s = gouge::sample::generate(so);
  for (auto& k : s.kinds) k = Kind::bulk;
  gouge::SimulationParameters p;
  p.material.restitution_n = 0.9;
  gouge::Simulation<> sim(s, p);
  std::mt19937_64 rng(11);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  Vec2 p0 = Vec2::Zero();
  for (std::size_t k = 0; k < sim.size(); ++k) {
    sim.set_velocity(k, {0.2 * u(), 0.2 * u()}, 0.2 * u());
    p0 += sim.mass(k) * sim.velocity(k);
  }
  double p_scale = 0;
  for (std::size_t k = 0; k < sim.size(); ++k) p_scale += sim.mass(k) * sim.velocity(k).norm();
  std::uint32_t max_contacts = 0;
  for (int step = 0; step < 1500; ++step) {
    sim.step();
    Vec2 pm = Vec2::Zero(), f = Vec2::Zero();
    for (std::size_t k = 0; k < sim.size(); ++k) {
      pm += sim.mass(k) * sim.velocity(k);
      f += sim.force(k);
    }
    max_contacts = std::max(max_contacts, sim.observe().contacts);
    REQUIRE((pm - p0).norm() < 1e-12 * p_scale);
    REQUIRE(f.norm() < 1e-12 * 400.0);  // Newton's third law, summed over all contacts
  }
  CHECK(max_contacts > 40);  // the particles did collide
}

TEST_CASE("time-step guard says which dt would do", "[sim][guard]") {
  const Sample s = gouge::sample::generate({});
  gouge::SimulationParameters p;
  p.dt = 0.005;  // the paper's Δt: Gear5 at 0.82-0.98 of its boundary for the fastest (rotational) mode
  CHECK_THROWS_WITH((gouge::Simulation<gouge::DefaultLaw, gouge::Gear5>(s, p)), Catch::Contains("use run.dt <="));
  const gouge::Simulation<gouge::DefaultLaw, gouge::VelocityVerlet> verlet(s, p);  // Verlet is well inside
  CHECK(verlet.time_step_limit().checked);
  CHECK(p.dt < 0.5 * verlet.time_step_limit().max_dt);
  p.dt = 0.0025;
  const gouge::Simulation<gouge::DefaultLaw, gouge::Gear5> gear(s, p);
  CHECK(p.dt <= gear.time_step_limit().max_dt);
  // the message names the Δt that would do, and that Δt passes
  p.dt = 0.005;
  try {
    gouge::Simulation<gouge::DefaultLaw, gouge::Gear5> refused(s, p);
    FAIL("no refusal");
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    const auto at = m.find("use run.dt <= ");
    REQUIRE(at != std::string::npos);
    p.dt = std::stod(m.substr(at + 14)) * (1 - 1e-3);
    CHECK_NOTHROW(gouge::Simulation<gouge::DefaultLaw, gouge::Gear5>(s, p));
  }
}

namespace {
/// A user's law whose stiffness is named otherwise than kn: the guard must still see it.
struct HertzLikeLaw {
  struct History {
    double unused = 0;
  };
  double stiffness = 4.0e4;  ///< N/m: 100× the paper's
  [[nodiscard]] gouge::ContactResult<History> evaluate(const gouge::ContactInput& in, const History& h) const noexcept {
    gouge::ContactResult<History> r;
    r.fn = -stiffness * in.delta;
    r.energy = 0.5 * stiffness * in.delta * in.delta;
    r.history = h;
    return r;
  }
  [[nodiscard]] gouge::StiffnessBound stiffness_bound() const noexcept { return {stiffness, 0.0, true}; }
};
static_assert(gouge::ContactLaw<HertzLikeLaw>);
}  // namespace

TEST_CASE("a user law's stiffness under any name is refused above its time step", "[sim][guard]") {
  const Sample s = gouge::sample::generate({});
  gouge::SimulationParameters p;
  p.dt = 0.005;
  CHECK_THROWS_WITH((gouge::Simulation<HertzLikeLaw, gouge::VelocityVerlet>(s, p, HertzLikeLaw{})),
                    Catch::Contains("use run.dt <="));
  p.dt = 0.0005;
  CHECK_NOTHROW(gouge::Simulation<HertzLikeLaw, gouge::VelocityVerlet>(s, p, HertzLikeLaw{}));
}

TEST_CASE("a period too narrow for the minimum image is refused", "[sim][guard]") {
  Sample s;
  s.height = 4.0;
  s.cells.push_back(rectangle(1.0, 2.0, 1.0, 1.0));  // reaches sqrt(2)/2 from its centroid
  s.cells.push_back(rectangle(2.0, 2.0, 1.0, 1.0));
  s.kinds = {Kind::bulk, Kind::bulk};
  s.width = 2.8;  // a pair could touch through both images
  CHECK_THROWS_WITH((gouge::Simulation<>(s, {})), Catch::Contains("both periodic images") && Catch::Contains("sample.nx"));
  // the sample generator's narrowest lattice: cells wider than a quarter of the period
  gouge::sample::SampleOptions o;
  o.nx = 3;
  CHECK_THROWS_WITH((gouge::Simulation<>(gouge::sample::generate(o), {})), Catch::Contains("both periodic images"));
  o.nx = 6;
  CHECK_NOTHROW(gouge::Simulation<>(gouge::sample::generate(o), {}));
}

TEST_CASE("NaN and containment stop the step with the particle ids", "[sim][guard]") {
  const unsigned threads = GENERATE(1U, 3U);  // the serial loop and the threads' (test_thread_pool.cpp)
  CAPTURE(threads);
  Sample s;
  s.width = 40.0;
  s.height = 4.0;
  s.cells.push_back(rectangle(10.0, 2.0, 1.0, 1.0));
  s.cells.push_back(rectangle(12.0, 2.0, 1.0, 1.0));
  s.cells.push_back(rectangle(20.0, 2.0, 2.0, 2.0));
  s.cells.push_back(rectangle(20.0, 2.0, 0.5, 0.5));
  s.kinds = {Kind::bulk, Kind::bulk, Kind::bulk, Kind::bulk};
  {
    gouge::Simulation<> sim(s, {});
    sim.set_threads(threads);
    try {
      sim.step();
      FAIL("containment not detected");
    } catch (const gouge::SimulationError& e) {
      CHECK(e.kind() == gouge::SimulationError::Kind::containment);
      CHECK(e.step() == 1);
      CHECK(e.particles() == std::vector<std::uint32_t>{2, 3});
      CHECK_THAT(e.what(), Catch::Contains("particle 3 lies inside particle 2"));
    }
  }
  s.cells.resize(2);
  s.kinds.resize(2);
  gouge::Simulation<> sim(s, {});
  sim.set_threads(threads);
  sim.run(3);
  sim.set_velocity(1, {std::nan(""), 0.0}, 0.0);
  try {
    sim.step();
    FAIL("NaN not detected");
  } catch (const gouge::SimulationError& e) {
    CHECK(e.kind() == gouge::SimulationError::Kind::non_finite);
    CHECK(e.step() == 4);
    CHECK(e.particles() == std::vector<std::uint32_t>{1});
  }
}

TEST_CASE("a state the neighbour list cannot take stops the step with a SimulationError", "[sim][guard]") {
  // huge or infinite velocities: the predicted positions fail VerletList::build's input checks,
  // which the step reports as its SimulationError (the driver then saves the failed state)
  Sample s;
  s.width = 40.0;
  s.height = 4.0;
  s.cells.push_back(rectangle(10.0, 2.0, 1.0, 1.0));
  s.cells.push_back(rectangle(12.0, 2.0, 1.0, 1.0));
  s.cells.push_back(rectangle(20.0, 2.0, 1.0, 1.0));
  s.kinds = {Kind::bulk, Kind::bulk, Kind::bulk};
  const auto failure = [&](const gouge::Vec2& v, std::uint32_t particle) {
    gouge::Simulation<> sim(s, {});
    sim.run(3);
    sim.set_velocity(particle, v, 0.0);
    try {
      sim.step();
    } catch (const gouge::SimulationError& e) {
      CHECK(sim.steps() == 3);  // the failed step is not counted
      return e;
    }
    FAIL("no SimulationError");
    throw std::logic_error("unreachable");
  };
  SECTION("x beyond 10^9 periods") {
    const gouge::SimulationError e = failure({1e300, 0.0}, 1);
    CHECK(e.kind() == gouge::SimulationError::Kind::out_of_range);
    CHECK(e.step() == 4);
    CHECK(e.particles() == std::vector<std::uint32_t>{1});
    CHECK_THAT(e.what(), Catch::StartsWith("step 4: ") && Catch::Contains("neighbour grid") &&
                             Catch::Contains("particle(s) 1 at (5e+297, 2) m") && Catch::Contains("10^9 periods"));
  }
  SECTION("an infinite position") {
    const gouge::SimulationError e = failure({0.0, -std::numeric_limits<double>::infinity()}, 2);
    CHECK(e.kind() == gouge::SimulationError::Kind::non_finite);
    CHECK(e.step() == 4);
    CHECK(e.particles() == std::vector<std::uint32_t>{2});
    CHECK_THAT(e.what(), Catch::StartsWith("step 4: ") && Catch::Contains("2 at (20, -inf) m"));
  }
  SECTION("a spread over 2^24 interaction ranges in y") {
    const gouge::SimulationError e = failure({0.0, 1e12}, 0);
    CHECK(e.kind() == gouge::SimulationError::Kind::out_of_range);
    CHECK(e.step() == 4);
    CHECK(e.particles() == std::vector<std::uint32_t>{1, 0});  // the lowest, then the highest
    CHECK_THAT(e.what(), Catch::StartsWith("step 4: ") && Catch::Contains("spread over") &&
                             Catch::Contains("2^24 interaction ranges"));
  }
}

TEMPLATE_TEST_CASE("sheared 16x16 sample: deterministic, exact checkpoints, no NaN", "[sim][shear]",
                   gouge::Gear5, gouge::VelocityVerlet) {
  const Sample s = gouge::sample::generate({});
  gouge::SimulationParameters p;
  p.shear_rate = 1e-3;  // fast, to see contacts change within a short test
  const std::uint64_t per = std::is_same_v<TestType, gouge::Gear5> ? 2 : 1;  // the same time at Gear's stable Δt
  p.dt /= static_cast<double>(per);
  using Sim = gouge::Simulation<gouge::DefaultLaw, TestType>;
  Sim a(s, p), b(s, p);
  a.run(600 * per);
  b.run(600 * per);
  CHECK(trajectory_hash(a) == trajectory_hash(b));

  // checkpoint after 600 steps, restore into a fresh simulation, continue both
  gouge::io::BinaryWriter w("test state", 1);
  a.serialize(w);
  Sim c(s, p);
  gouge::io::BinaryReader r(w.bytes(), "a.bin", "test state", 1);
  c.serialize(r);
  CHECK_NOTHROW(r.finish());
  a.run(400 * per);
  c.run(400 * per);
  CHECK(trajectory_hash(a) == trajectory_hash(c));
  CHECK(a.observe().stored_energy == c.observe().stored_energy);
  const auto o = a.observe();
  CHECK(o.contacts > a.bulk_count());  // the packed tiling is in contact everywhere
  CHECK(std::isfinite(o.kinetic));
  CHECK(o.shear_force > 0.0);
  CHECK(o.normal_force > 0.0);
  // virial identity: in (quasi-static) equilibrium Σ f_x l_y = Σ_walls F_x y and Σ f_y l_y = Σ_walls F_y y,
  // so the contact stress matches the wall stresses
  CHECK(o.contact_stress(1, 1) == Approx(o.normal_stress).epsilon(0.05));
  CHECK(-o.contact_stress(0, 1) == Approx(o.shear_stress).epsilon(0.1));

  // a checkpoint of another sample is refused
  gouge::sample::SampleOptions small;
  small.nx = 8;
  small.ny = 8;
  Sim d(gouge::sample::generate(small), p);
  gouge::io::BinaryReader r2(w.bytes(), "a.bin", "test state", 1);
  CHECK_THROWS_WITH(d.serialize(r2), Catch::Contains("does not fit"));
}

TEST_CASE("the separations kept between steps change nothing: forgetting them every step gives the same run",
          "[sim][shear]") {
  // A restore forgets the per-pair separations and vertex motions by which step() skips the
  // separating-axis test of pairs still far apart; b is restored from itself after every step, so
  // it always tests. A wrongly skipped pair would miss a contact and change the trajectory.
  const Sample s = gouge::sample::generate({});
  gouge::SimulationParameters p;
  p.shear_rate = 1e-3;
  using Sim = gouge::Simulation<>;
  Sim a(s, p), b(s, p);
  const auto record_bits = [](const Sim& sim) {
    std::vector<double> v;
    for (const auto& r : sim.records())
      v.insert(v.end(), {r.history.xi, r.fn, r.ft, r.xi, r.delta, r.length, r.energy, r.px, r.py, r.nx, r.ny, r.sx,
                         r.sy, static_cast<double>(r.active), static_cast<double>(r.sliding)});
    std::vector<std::uint64_t> bits(v.size());
    std::memcpy(bits.data(), v.data(), v.size() * sizeof(double));
    return bits;
  };
  bool same = true;
  for (int k = 0; k < 400 && same; ++k) {
    a.step();
    b.step();
    gouge::io::BinaryWriter w("test state", 1);
    b.serialize(w);
    gouge::io::BinaryReader r(w.bytes(), "b.bin", "test state", 1);
    b.serialize(r);
    same = trajectory_hash(a) == trajectory_hash(b) && record_bits(a) == record_bits(b);
  }
  CHECK(same);
  CHECK(a.observe().stored_energy == b.observe().stored_energy);
}

TEST_CASE("K0: profile and affine estimates on prescribed velocity fields", "[sim][k0]") {
  gouge::sample::SampleOptions so;
  so.nx = 8;
  so.ny = 8;
  const Sample s = gouge::sample::generate(so);
  gouge::SimulationParameters p;
  p.shear_rate = 1e-3;
  gouge::Simulation<> sim(s, p);
  // uniform flow: the profile is flat and K0 equals the kinetic energy
  for (std::size_t k = 0; k < sim.size(); ++k)
    if (sim.kind(k) == Kind::bulk) sim.set_velocity(k, {0.01, 0.0}, 0.0);
  CHECK(sim.observe().k0_profile == 0.0);  // nothing accumulated yet
  sim.accumulate_profile();
  sim.accumulate_profile();
  auto o = sim.observe();
  CHECK(o.profile_samples == 2);
  CHECK(o.k0_profile == Approx(o.kinetic_translational).epsilon(1e-12));
  // affine flow between the walls: the affine K0 equals the kinetic energy
  const auto wv = sim.wall_velocities();
  for (std::size_t k = 0; k < sim.size(); ++k) {
    if (sim.kind(k) != Kind::bulk) continue;
    const double y = sim.position(k).y();
    sim.set_velocity(k, {wv.bottom + (wv.top - wv.bottom) * (y - sim.bottom_line()) / sim.gap(), 0.0}, 0.0);
  }
  o = sim.observe();
  CHECK(o.k0_affine == Approx(o.kinetic_translational).epsilon(1e-12));
  sim.reset_profile();
  CHECK(sim.observe().profile_samples == 0);
}

TEST_CASE("with_integrator turns the integrator's name into its type", "[sim][api]") {
  for (const char* name : {"gear5", "verlet"}) {
    const std::string used = gouge::with_integrator(gouge::integrator_kind_from_string(name),
                                                    []<class I>(std::type_identity<I>) { return std::string(I::name); });
    CHECK(used == name);
  }
  CHECK_THROWS_WITH(gouge::integrator_kind_from_string("rk4"), Catch::Contains("run.integrator"));
}

TEST_CASE("observers are called at the chosen interval", "[sim][api]") {
  gouge::sample::SampleOptions so;
  so.nx = 5;
  so.ny = 5;
  gouge::Simulation<> sim(gouge::sample::generate(so), {});
  std::vector<std::uint64_t> seen;
  sim.run(100, 25, [&](const auto& s) { seen.push_back(s.steps()); });
  CHECK(seen == std::vector<std::uint64_t>{25, 50, 75, 100});
  sim.run(10, 0, [&](const auto&) { FAIL("every = 0 never observes"); });
  CHECK(sim.steps() == 110);
}
