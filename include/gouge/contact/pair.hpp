#pragma once
/// @file
/// From the overlap of two polygons and the motion of the two bodies to the contact law's input,
/// and from the law's result to the forces and torques on both bodies.

#include <gouge/contact/law.hpp>
#include <gouge/geometry/overlap.hpp>
#include <gouge/geometry/vec.hpp>

#include <cmath>

namespace gouge {

/// Where and how two polygons touch: the part of an Overlap the force needs.
struct ContactGeometry {
  Vec2 point = Vec2::Zero();  ///< application point c: centroid of the overlap
  Vec2 normal{1, 0};          ///< unit normal n from i into j
  double length = 0;          ///< |S| (m)
  double area = 0;            ///< overlap area a (m²)
  bool fallback = false;      ///< true when S vanished and the fallback normal/length were used
};

/// Contact geometry of a non-empty overlap. When the contact line vanishes (symmetric deep
/// overlaps; model notes) the caller's fallback normal and length are used: the previous step's,
/// or for a new contact the centre line and √a.
[[nodiscard]] inline ContactGeometry contact_geometry(const geometry::Overlap& o, const Vec2& fallback_normal,
                                                      double fallback_length) noexcept {
  ContactGeometry g;
  g.point = o.centroid;
  g.area = o.area;
  if (o.has(geometry::OverlapFlag::vanishing_line) || !(o.length > 0)) {
    g.normal = fallback_normal;
    g.length = fallback_length > 0 ? fallback_length : std::sqrt(o.area);
    g.fallback = true;
  } else {
    g.normal = o.normal;
    g.length = o.length;
  }
  return g;
}

/// Position and motion of a rigid body (for j: its periodic image next to i).
struct BodyMotion {
  Vec2 x = Vec2::Zero();  ///< centre of mass (m)
  Vec2 v = Vec2::Zero();  ///< velocity (m/s)
  double omega = 0;       ///< angular velocity (rad/s)
};

/// The law's input for contact g between bodies i and j (m_eff as in ContactInput).
[[nodiscard, gnu::always_inline]] inline ContactInput contact_input(const ContactGeometry& g, const BodyMotion& i, const BodyMotion& j,
                                                double m_eff, double dt) noexcept {
  const Vec2 vc = (i.v + spin_velocity(i.omega, g.point - i.x)) - (j.v + spin_velocity(j.omega, g.point - j.x));
  ContactInput in;
  in.area = g.area;
  in.length = g.length;
  in.delta = g.length > 0 ? g.area / g.length : 0.0;
  in.normal = g.normal;
  in.vn = vc.dot(g.normal);
  in.vt = vc.dot(perp(g.normal));
  in.omega_rel = i.omega - j.omega;
  in.m_eff = m_eff;
  in.dt = dt;
  return in;
}

/// Force on i (j gets −force) and the torques about each centre of mass.
struct PairLoads {
  Vec2 force_i = Vec2::Zero();  ///< N/m
  double torque_i = 0;          ///< N (torque per unit thickness)
  double torque_j = 0;          ///< N
};

/// Loads on i and j from a law result at contact point g.point; Newton's third law holds exactly.
template <class History>
[[nodiscard, gnu::always_inline]] inline PairLoads pair_loads(const ContactResult<History>& r, const ContactGeometry& g, const Vec2& xi,
                                   const Vec2& xj) noexcept {
  PairLoads l;
  l.force_i = r.fn * g.normal + r.ft * perp(g.normal);
  l.torque_i = cross(g.point - xi, l.force_i) + r.couple;
  l.torque_j = -cross(g.point - xj, l.force_i) - r.couple;
  return l;
}

}  // namespace gouge
