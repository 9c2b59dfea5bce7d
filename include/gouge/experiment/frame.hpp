#pragma once
/// @file
/// An owned copy of what a VTK snapshot shows (particles and contacts of one instant), filled from
/// a Simulation without allocating once its buffers have grown, checkpointable, and written as a
/// pair of .vtp files.

#include <gouge/geometry/vec.hpp>
#include <gouge/io/vtk.hpp>
#include <gouge/sim/simulation.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <vector>

namespace gouge::experiment {

/// Particles and contacts of one instant, in world coordinates with x wrapped into [0, L_x).
struct Frame {
  std::uint64_t step = 0;  ///< step of the state
  double time = 0;         ///< its time (s)
  std::vector<Vec2> vertices;              ///< polygon vertices, concatenated
  std::vector<std::uint32_t> offsets;      ///< n + 1 offsets into vertices
  std::vector<Vec2> velocity, force;       ///< per particle (m/s, N/m)
  std::vector<double> omega, angle, theta, torque;  ///< ω, θ wrapped to (−π, π], θ accumulated, torque
  std::vector<std::int32_t> kind;          ///< 0 bulk, 1 bottom wall, 2 top wall
  std::vector<std::int64_t> id;            ///< sample index
  std::vector<Vec2> from, to, point, normal;                 ///< per contact
  std::vector<double> fn, ft, delta, xi;                     ///< per contact
  std::vector<std::uint8_t> sliding;                         ///< per contact
  std::vector<std::int64_t> pi, pj;                          ///< per contact: particle ids

  /// Archive visitation (gouge/io/archive.hpp).
  template <class Archive>
  void serialize(Archive& ar) {
    ar(step, time, vertices, offsets, velocity, force, omega, angle, theta, torque, kind, id);
    ar(from, to, point, normal, fn, ft, delta, xi, sliding, pi, pj);
  }

  /// Copies the current state of `sim` (buffers keep their capacity).
  template <class Sim>
  void capture(const Sim& sim) {
    const double w = sim.width();
    const auto wrap = [w](double x) { return x - w * std::floor(x / w); };
    step = sim.steps();
    time = sim.time();
    clear();
    offsets.push_back(0);
    for (std::size_t k = 0; k < sim.size(); ++k) {
      const Vec2 x = sim.position(k);
      const Vec2 c(wrap(x.x()), x.y());
      const double th = sim.rotation(k), cs = std::cos(th), sn = std::sin(th);
      for (const Vec2& b : sim.body_vertices(k)) vertices.emplace_back(c.x() + cs * b.x() - sn * b.y(), c.y() + sn * b.x() + cs * b.y());
      offsets.push_back(static_cast<std::uint32_t>(vertices.size()));
      velocity.push_back(sim.velocity(k));
      force.push_back(sim.force(k));
      omega.push_back(sim.angular_velocity(k));
      angle.push_back(std::remainder(th, 2 * std::numbers::pi));
      theta.push_back(th);
      torque.push_back(sim.torque(k));
      kind.push_back(static_cast<std::int32_t>(sim.kind(k)));
      id.push_back(static_cast<std::int64_t>(k));
    }
    sim.for_each_contact([&](const ContactView& cv) {
      const double xi_raw = sim.position(cv.i).x(), shift = wrap(xi_raw) - xi_raw;
      const Vec2 a(xi_raw + shift, sim.position(cv.i).y());
      from.push_back(a);
      to.push_back(a + cv.branch);
      point.emplace_back(cv.point.x() + shift, cv.point.y());
      normal.push_back(cv.normal);
      fn.push_back(cv.fn);
      ft.push_back(cv.ft);
      delta.push_back(cv.delta);
      xi.push_back(cv.xi);
      sliding.push_back(cv.sliding ? 1 : 0);
      pi.push_back(cv.i);
      pj.push_back(cv.j);
    });
  }

  /// Empties every buffer (capacity kept).
  void clear();

  /// Writes `stem`_particles.vtp and `stem`_contacts.vtp (atomically). Throws io::IoError.
  void write(const std::filesystem::path& stem, io::VtkEncoding encoding) const;
};

}  // namespace gouge::experiment
