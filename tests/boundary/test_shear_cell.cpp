// The shear cell: wall modes, minimum image, and driven walls that move exactly on their lines.
#include <gouge/boundary/shear_cell.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>

#include <catch2/catch.hpp>

#include <vector>

using gouge::sample::Kind;

TEST_CASE("wall velocities differ by the shear rate times the gap", "[boundary]") {
  const auto sym = gouge::wall_velocities(gouge::WallMode::symmetric, 2e-3, 15.0);
  CHECK(sym.bottom == Approx(-0.015));
  CHECK(sym.top == Approx(0.015));
  const auto fixed = gouge::wall_velocities(gouge::WallMode::bottom_fixed, 2e-3, 15.0);
  CHECK(fixed.bottom == 0.0);
  CHECK(fixed.top == Approx(0.03));
  CHECK(gouge::wall_mode_from_string("bottom_fixed") == gouge::WallMode::bottom_fixed);
  CHECK(gouge::to_string(gouge::wall_mode_from_string("symmetric")) == "symmetric");
  CHECK_THROWS_WITH(gouge::wall_mode_from_string("up"), Catch::Contains("bottom_fixed"));
}

TEST_CASE("minimum image lies within half a period", "[boundary]") {
  CHECK(gouge::minimum_image(0.3, 16.0) == 0.3);
  CHECK(gouge::minimum_image(15.8, 16.0) == Approx(-0.2));
  CHECK(gouge::minimum_image(-33.0, 16.0) == Approx(-1.0));
  CHECK(std::abs(gouge::minimum_image(8.0, 16.0)) == 8.0);
}

TEST_CASE("wall layers move horizontally at constant velocity, never vertically, never rotate",
          "[boundary][sim]") {
  gouge::sample::SampleOptions so;
  so.nx = 8;
  so.ny = 8;
  const auto s = gouge::sample::generate(so);
  for (const auto mode : {gouge::WallMode::symmetric, gouge::WallMode::bottom_fixed}) {
    gouge::SimulationParameters p;
    p.shear_rate = 1e-3;
    p.wall_mode = mode;
    gouge::Simulation<> sim(s, p);
    std::vector<gouge::Vec2> start;
    for (std::size_t k = 0; k < sim.size(); ++k) start.push_back(sim.position(k));
    sim.run(2000);
    const auto v = sim.wall_velocities();
    CHECK(v.top - v.bottom == Approx(p.shear_rate * sim.gap()));
    CHECK(sim.strain() == Approx(p.shear_rate * sim.time()));
    std::size_t walls = 0;
    for (std::size_t k = 0; k < sim.size(); ++k) {
      if (sim.kind(k) == Kind::bulk) continue;
      ++walls;
      const double vx = sim.kind(k) == Kind::top_wall ? v.top : v.bottom;
      CHECK(sim.position(k).x() == Approx(start[k].x() + vx * sim.time()).epsilon(1e-14));
      CHECK(sim.position(k).y() == start[k].y());
      CHECK(sim.rotation(k) == 0.0);
      CHECK(sim.velocity(k).x() == Approx(vx).epsilon(1e-14));  // Gear keeps v Δt
      CHECK(sim.velocity(k).y() == 0.0);
      CHECK(sim.angular_velocity(k) == 0.0);
    }
    CHECK(walls == 16);
    // no pair of the same wall layer is ever a candidate
    for (const auto& pr : sim.pairs()) {
      const Kind a = sim.kind(pr.i), b = sim.kind(pr.j);
      CHECK((a == Kind::bulk || a != b));
    }
  }
}
