#pragma once
// What bench_shear and overlap_coherence share: the sheared samples bench_shear times (their
// parameters and the checkpoint files GOUGE_BENCH_STATE keeps them in) and the contacts of a
// step as the force loop clips them.
#include <gouge/boundary/shear_cell.hpp>
#include <gouge/geometry/box.hpp>
#include <gouge/geometry/polygon.hpp>
#include <gouge/sim/simulation.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace gouge::bench {

/// The archive kind of the kept states.
inline constexpr const char* state_kind = "bench_shear state";

/// The parameters of bench_shear's sheared samples.
[[nodiscard]] inline SimulationParameters shear_parameters() {
  SimulationParameters p;
  // 100× the paper's rate so that the transient (strain 0.125) takes 20,000 steps. A step's cost
  // is set by the contact network; the faster rate only rebuilds the Verlet list more often
  // (about every 400 steps), so the paper's rate runs slightly faster.
  p.shear_rate = 1.25e-3;
  // Gear5 at the paper's Δt = 0.005 s is refused by the time-step rule for experiments (its
  // fastest rotational mode sits at 0.82-0.98 of the stability boundary); the rows keep it so
  // that the cost of a step compares with earlier builds. The work of a step does not depend
  // on which integrator moves the particles.
  p.check_time_step = false;
  return p;
}

/// The file in `dir` that keeps the N × N state after `transient` steps of integrator `integ`.
[[nodiscard]] inline std::filesystem::path state_file(const std::filesystem::path& dir, std::string_view integ, int n,
                                                      std::uint64_t transient) {
  return dir / ("shear_" + std::string(integ) + "_" + std::to_string(n) + "_" + std::to_string(transient) + ".bin");
}

/// A contact of the last step as the force loop clips it: i's world vertices, j's periodic image
/// next to i, and their bounding boxes.
struct ContactPolygons {
  std::uint32_t i = 0, j = 0;
  geometry::Polygon a, b;
  geometry::Box box_a, box_b;
};

/// Calls f(const ContactPolygons&) for every contact of sim's last step, in list order.
template <class Sim, class F>
void for_each_contact_polygons(const Sim& sim, F&& f) {
  sim.for_each_contact([&](const ContactView& c) {
    const double shift = image_shift(sim.position(c.j).x() - sim.position(c.i).x(), sim.width());
    ContactPolygons k;
    k.i = c.i;
    k.j = c.j;
    for (const Vec2& v : sim.vertices(c.i)) k.a.push_back(v);
    for (const Vec2& v : sim.vertices(c.j)) k.b.push_back({v.x() - shift, v.y()});
    k.box_a = geometry::bounding_box(k.a.vertices());
    k.box_b = geometry::bounding_box(k.b.vertices());
    f(std::as_const(k));
  });
}

}  // namespace gouge::bench
